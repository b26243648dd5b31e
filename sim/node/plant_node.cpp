#include "plant_node.hpp"

#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <optional>
#include <thread>

#include "plant_messages.hpp"
#include "vtol/common/actuator_command_check.hpp"
#include "vtol/common/endpoint.hpp"
#include "vtol/common/lockstep.hpp"
#include "vtol/common/log.hpp"
#include "vtol/common/shutdown.hpp"
#include "vtol/common/source_tally.hpp"
#include "vtol/common/waitset.hpp"
#include "truth_messages.hpp"

namespace vtol::sim {

namespace {

using Clock = std::chrono::steady_clock;

// Waits are cut into slices this long so that a shutdown request is seen promptly.
constexpr double kWaitSlice_s = 0.1;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", s);
  return buf;
}

// A recurring complaint is logged the first few times, then every thousandth time.
bool worth_logging(std::uint64_t count) { return count <= 10 || count % 1000 == 0; }

}  // namespace

PlantNodeConfig parse_plant_node_config(const ConfigNode& root) {
  const ConfigNode n = root["node"];
  n.allow_only({"resend_after_s", "give_up_after_s", "end_after_crash_s", "status_period_s", "observer_settle_s"});
  PlantNodeConfig c;
  c.resend_after_s = n.get_double_in("resend_after_s", 0.01, 60.0);
  c.give_up_after_s = n.get_double_in("give_up_after_s", c.resend_after_s, 3600.0);
  c.end_after_crash_s = n.get_double_in("end_after_crash_s", 0.0, 60.0);
  c.status_period_s = n.get_double_in("status_period_s", 0.01, 3600.0);
  c.observer_settle_s = n.get_double_in("observer_settle_s", 0.0, 60.0);
  return c;
}

struct PlantNode::Impl {
  Impl(bus::Participant& p, TiltrotorPlant& pl, PlantNodeOptions o)
      : plant(pl), options(std::move(o)), log(options.id), control_dt_s(plant.control_period_s()),
        control_period_ns(std::llround(control_dt_s * 1e9)), last_step(static_cast<std::uint64_t>(std::llround(options.duration_s / control_dt_s))),
        command(p, "ActuatorCommand", "command_every"), injection(p, "FaultInjection"), vehicle_state(p, "VehicleState"),
        actuator_state(p, "ActuatorState"), sim_step(p, "SimStep"), sim_end(p, "SimEnd"), status(p, "ComponentStatus"), command_waitset(p),
        command_loss(options.command_loss, plant.vehicle()), trace(options.id) {
    command_waitset.attach(command);
    if (options.mode == ClockMode::kLockstep && !(options.lockstep_components.empty() && options.lockstep_observers.empty())) {
      barrier.emplace(p, options.lockstep_components, options.lockstep_observers);
      barrier->trace_acks(&trace);
    }
  }

  enum class StepOutcome { kProceed, kShutdown, kGaveUp };

  TiltrotorPlant& plant;
  const PlantNodeOptions options;
  Log log;
  const double control_dt_s;
  const std::int64_t control_period_ns;
  const std::uint64_t last_step;
  bus::Reader<vtol_msg_ActuatorCommand> command;
  bus::Reader<vtol_msg_FaultInjection> injection;
  bus::Writer<vtol_msg_VehicleState> vehicle_state;
  bus::Writer<vtol_msg_ActuatorState> actuator_state;
  bus::Writer<vtol_msg_SimStep> sim_step;
  bus::Writer<vtol_msg_SimStep> sim_end;  // the final SimStep again, alone: what hosted components end on
  bus::Writer<vtol_msg_ComponentStatus> status;
  std::optional<bus::LockstepBarrier> barrier;
  bus::WaitSet command_waitset;
  CommandLossGuard command_loss;
  bus::SourceTally command_sources;  // every ActuatorCommand taken, by header.source
  bus::StepTrace trace;  // $VTOL_STEP_TRACE: publish, published, ack:<component>, command, released, stepped

  vtol_msg_VehicleState vehicle_msg{};
  vtol_msg_ActuatorState actuator_msg{};
  vtol_msg_SimStep step_msg{};
  vtol_msg_ActuatorCommand command_msg{};
  std::uint64_t step = 0;
  // The step of the command the actuators follow (none yet, or a failsafe): published with
  // the state it led to, so a consumer pairs a sample with what drove it in realtime too.
  std::optional<std::uint64_t> applied_command_step;
  std::optional<double> crash_time_s;
  double next_status_time_s = 0.0;
  std::uint64_t bad_commands = 0;
  std::uint64_t realtime_overruns = 0;

  double time_s() const { return static_cast<double>(step) * control_dt_s; }
  std::int64_t stamp_ns() const { return static_cast<std::int64_t>(step) * control_period_ns; }
  bool is_final() const {
    return step >= last_step || (crash_time_s && time_s() + 1e-9 >= *crash_time_s + options.config.end_after_crash_s);
  }

  void publish_step(bool final_step);
  void publish_status(vtol_msg_ComponentState state);
  void apply(const vtol_msg_ActuatorCommand& c);
  void heard(const vtol_msg_ActuatorCommand& c);
  void apply_newest_command();
  void take_injections();
  bool wait_discovery();
  bool wait_command(double timeout_s);
  StepOutcome await_step(bool final_step);
  void pace_realtime(Clock::time_point start);
  int run();
};

void PlantNode::Impl::publish_step(bool final_step) {
  plant::to_message(plant.vehicle_state(), vehicle_msg);
  // Not physics but the plant node's own account: what the judge measures command gaps by.
  vehicle_msg.command_age_s = command_loss.command_age_s(time_s());
  plant::to_message(plant.actuator_state(), actuator_msg);
  actuator_msg.applied_command_known = applied_command_step.has_value();
  actuator_msg.applied_command_step = applied_command_step.value_or(0);
  bus::stamp(vehicle_msg, step, stamp_ns(), options.id);
  bus::stamp(actuator_msg, step, stamp_ns(), options.id);
  bus::stamp(step_msg, step, stamp_ns(), options.id);
  step_msg.dt_s = control_dt_s;
  step_msg.final_step = final_step;
  vehicle_state.write(vehicle_msg);
  actuator_state.write(actuator_msg);
  sim_step.write(step_msg);
  if (final_step) sim_end.write(step_msg);
}

void PlantNode::Impl::publish_status(vtol_msg_ComponentState state) {
  const PlantCounters& c = plant.counters();
  vtol_msg_ComponentStatus s{};
  bus::stamp(s, step, stamp_ns(), options.id);
  std::snprintf(s.component, sizeof s.component, "%s", options.id.c_str());
  s.rejected_samples = c.values_rejected + c.commands_rejected + c.faults_rejected;
  s.clamped_samples = c.values_clamped;
  s.deadline_misses = command.status().deadline_missed_total + realtime_overruns;
  s.state = state;
  const bool degraded = s.rejected_samples > 0 || command_loss.in_loss();
  if (state == vtol_msg_COMPONENT_RUNNING && degraded) s.state = vtol_msg_COMPONENT_DEGRADED;
  std::snprintf(s.message, sizeof s.message,
                "t=%.3f s: rejected %" PRIu64 " NaN/Inf values, %" PRIu64 " wrong-size commands, %" PRIu64
                " faults; clamped %" PRIu64 "; commands stale %.3f s",
                time_s(), c.values_rejected, c.commands_rejected, c.faults_rejected, c.values_clamped, command_loss.stale_time_s());
  status.write(s);
}

void PlantNode::Impl::apply(const vtol_msg_ActuatorCommand& c) {
  const CommandReport r = plant.apply_command(from_message(c));
  if (r.accepted) applied_command_step = c.header.step;
  if (r.accepted && r.rejected_nonfinite == 0 && r.clamped == 0) return;
  if (!worth_logging(++bad_commands)) return;
  const std::string at = "step " + std::to_string(step) + ": ";
  if (!r.accepted) {  // the plant refuses a command only for its actuator count
    const std::optional<std::string> mismatch = actuator_count_mismatch(c, plant.vehicle().actuator_count());
    log.warn(at + mismatch.value_or("ActuatorCommand") + ": rejected, the last good command held");
  } else {
    log.warn(at + "ActuatorCommand from '" + c.header.source + "': " + std::to_string(r.rejected_nonfinite) +
             " NaN/Inf values rejected (previous value held), " + std::to_string(r.clamped) + " clamped to the actuator range");
  }
}

// Who commands the actuators: the first command of each source is logged, and the count of
// every source at the end.
void PlantNode::Impl::heard(const vtol_msg_ActuatorCommand& c) {
  if (command_sources.count(c.header.source)) {
    log.info("step " + std::to_string(step) + ": first ActuatorCommand from '" + c.header.source + "'");
  }
}

// Realtime (and free-running): the newest command, or the command-loss rule without one.
void PlantNode::Impl::apply_newest_command() {
  const std::string at = "step " + std::to_string(step) + " (" + seconds_text(time_s()) + ")";
  const int taken = command.take_each([&](const vtol_msg_ActuatorCommand& c) {
    heard(c);
    command_msg = c;
  });
  if (taken > 0) {
    apply(command_msg);
    if (const auto lasted_s = command_loss.fresh(time_s())) {
      log.info(at + ": ActuatorCommands again after " + seconds_text(*lasted_s) + " without; stale " +
               seconds_text(command_loss.stale_time_s()) + " in all");
    }
    return;
  }
  const bool failsafe_before = command_loss.failsafe_active();
  const auto failsafe = command_loss.stale(time_s(), plant.command());
  if (command_loss.loss_began()) {
    log.warn(at + ": no fresh ActuatorCommand for over " + seconds_text(command_loss.config().report_after_s) +
             "; holding the last one for " + seconds_text(command_loss.config().hold_s));
  }
  if (failsafe) {
    plant.apply_command(*failsafe);
    applied_command_step.reset();
  }
  if (!failsafe_before && command_loss.failsafe_active()) {
    log.warn(at + ": commands lost for " + seconds_text(command_loss.config().hold_s) + ": failsafe " +
             to_string(command_loss.config().failsafe));
  }
}

void PlantNode::Impl::take_injections() {
  injection.take_each([&](const vtol_msg_FaultInjection& m) {
    const ActuatorFault fault = from_message(m);
    const InjectResult result = plant.inject(fault);
    const auto& actuators = plant.vehicle().actuators;
    const std::string name = fault.actuator >= 0 && fault.actuator < static_cast<int>(actuators.size())
                                 ? actuators[fault.actuator].name
                                 : "actuator " + std::to_string(fault.actuator);
    if (result != InjectResult::kAccepted) {
      log.warn("FaultInjection from '" + std::string(m.header.source) + "' on " + name + " rejected: " + describe(result));
      return;
    }
    std::string when = "at " + seconds_text(fault.at_time_s);
    if (fault.at_time_s < time_s()) when += " (already past: from now on)";
    log.info("FaultInjection on " + name + (fault.kind == FaultKind::kLoss ? " loss, efficiency " : " lock at ") +
             std::to_string(fault.value) + " " + when);
  });
}

bool PlantNode::Impl::wait_discovery() {
  const auto start = Clock::now();
  if (barrier) log.info("waiting for lockstep components: " + join(barrier->expected()) + " and an ActuatorCommand writer");
  const auto readers = static_cast<std::uint32_t>(options.wait_readers);
  while (!ShutdownSignal::requested()) {
    const bool acks = !barrier || barrier->wait_discovered(kWaitSlice_s);
    const bool commander = !barrier || command.status().matched_writers > 0;
    // Its truth's readers (sensing, the judge, the recorder), and as many of the step: hosted
    // components read SimEnd, the recorder and a test's commander SimStep.
    const bool observed =
        vehicle_state.matched_readers() >= readers && sim_step.matched_readers() + sim_end.matched_readers() >= readers;
    if (acks && commander && observed) {
      if (readers > 0) {
        const auto settled = Clock::now();
        while (!ShutdownSignal::requested() && seconds_since(settled) < options.config.observer_settle_s) {
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
      }
      return !ShutdownSignal::requested();
    }
    if (seconds_since(start) >= options.config.give_up_after_s) {
      std::string what;
      if (!acks) what += "StepAck writers of " + join(barrier->expected()) + " (not all found); ";
      if (!commander) what += "an ActuatorCommand writer; ";
      if (!observed) what += std::to_string(readers) + " readers of VehicleState and of SimStep or SimEnd; ";
      log.error("not discovered after " + seconds_text(seconds_since(start)) + ": " + what.substr(0, what.size() - 2));
      return false;
    }
    if (!barrier) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

bool PlantNode::Impl::wait_command(double timeout_s) {
  const auto start = Clock::now();
  for (;;) {
    bool found = false;
    command.take_each([&](const vtol_msg_ActuatorCommand& c) {
      heard(c);
      if (c.header.step == step) {
        command_msg = c;
        found = true;
        trace.mark(step, "command");
      }
    });
    if (found) return true;
    const double left = timeout_s - seconds_since(start);
    if (left <= 0.0 || ShutdownSignal::requested()) return false;
    command_waitset.wait(std::min(left, kWaitSlice_s));
  }
}

PlantNode::Impl::StepOutcome PlantNode::Impl::await_step(bool final_step) {
  const auto start = Clock::now();
  for (;;) {
    std::vector<std::string> missing;
    const auto attempt = Clock::now();
    do {
      missing = barrier->wait_all(step, kWaitSlice_s, final_step);
      for (const auto& lost : barrier->take_dropped()) {
        log.warn("step " + std::to_string(step) + ": lockstep observer " + lost + " is gone (its StepAck writer left); going on without it");
      }
    } while (!missing.empty() && !ShutdownSignal::requested() && seconds_since(attempt) < options.config.resend_after_s);
    if (ShutdownSignal::requested()) return StepOutcome::kShutdown;
    if (missing.empty()) {
      // The final step is not integrated: it needs no command.
      if (final_step || wait_command(options.config.resend_after_s)) return StepOutcome::kProceed;
      if (ShutdownSignal::requested()) return StepOutcome::kShutdown;
      missing.push_back("ActuatorCommand of step " + std::to_string(step));
    }
    const double waited = seconds_since(start);
    if (waited >= options.config.give_up_after_s) {
      log.error("step " + std::to_string(step) + ": still missing " + join(missing) + " after " + seconds_text(waited) +
                ": giving up");
      return StepOutcome::kGaveUp;
    }
    log.warn("step " + std::to_string(step) + ": missing " + join(missing) + " after " + seconds_text(waited) + "; re-sending the step");
    publish_step(final_step);
  }
}

void PlantNode::Impl::pace_realtime(Clock::time_point start) {
  const auto due = start + std::chrono::nanoseconds(stamp_ns());
  while (!ShutdownSignal::requested()) {
    const auto now = Clock::now();
    if (now >= due) break;
    std::this_thread::sleep_for(std::min<Clock::duration>(due - now, std::chrono::milliseconds(100)));
  }
}

int PlantNode::Impl::run() {
  if ((barrier || options.wait_readers > 0) && !wait_discovery()) return ShutdownSignal::requested() ? 0 : 1;
  log.info("running " + std::to_string(last_step + 1) + " steps of " + seconds_text(control_dt_s) +
           (options.mode == ClockMode::kRealtime ? " in realtime" : barrier ? " in lockstep" : " free-running"));
  const auto start = Clock::now();
  while (!ShutdownSignal::requested()) {
    if (!crash_time_s && plant.vehicle_state().crashed) {
      crash_time_s = time_s();
      log.warn("crashed at " + seconds_text(time_s()));
    }
    const bool final_step = is_final();
    if (options.mode == ClockMode::kRealtime) pace_realtime(start);
    trace.mark(step, "publish");
    publish_step(final_step);
    trace.mark(step, "published");
    if (time_s() + 1e-9 >= next_status_time_s) {
      publish_status(vtol_msg_COMPONENT_RUNNING);
      while (next_status_time_s <= time_s() + 1e-9) next_status_time_s += options.config.status_period_s;
    }
    take_injections();
    if (barrier) {
      const StepOutcome outcome = await_step(final_step);
      if (outcome == StepOutcome::kGaveUp) {
        publish_status(vtol_msg_COMPONENT_FAILED);
        return 1;
      }
      if (outcome == StepOutcome::kShutdown) break;
      trace.mark(step, "released");
      if (!final_step) apply(command_msg);
    } else {
      apply_newest_command();
    }
    if (final_step) {
      log.info("final step " + std::to_string(step) + " at " + seconds_text(time_s()) + " after " + seconds_text(seconds_since(start)) +
               " wall clock");
      break;
    }
    plant.step_control_period();
    trace.mark(step, "stepped");
    ++step;
    if (options.mode == ClockMode::kRealtime && Clock::now() > start + std::chrono::nanoseconds(stamp_ns() + control_period_ns)) {
      ++realtime_overruns;
    }
  }
  if (command_loss.losses() > 0) {
    log.info("ActuatorCommands lost " + std::to_string(command_loss.losses()) + " time(s), longest " +
             seconds_text(command_loss.longest_loss_s()) + ", stale " + seconds_text(command_loss.stale_time_s()) + " in all");
  }
  log.info("ActuatorCommands heard by source: " + command_sources.text());
  publish_status(vtol_msg_COMPONENT_STOPPING);
  return 0;
}

PlantNode::PlantNode(bus::Participant& participant, TiltrotorPlant& plant, PlantNodeOptions options)
    : impl_(std::make_unique<Impl>(participant, plant, std::move(options))) {}

PlantNode::~PlantNode() = default;

int PlantNode::run() { return impl_->run(); }

}  // namespace vtol::sim
