#include "vtol/sensing/sensing_node.hpp"

#include <cinttypes>
#include <cstdio>
#include <optional>

#include "sensing_messages.hpp"
#include "vtol/common/endpoint.hpp"
#include "vtol/common/lockstep.hpp"
#include "vtol/common/log.hpp"
#include "vtol/common/shutdown.hpp"
#include "vtol/common/waitset.hpp"
#include "vtol/plant/truth_messages.hpp"
#include "vtol/sensing/sensor_model.hpp"
#include "vtol/sensing/signal_pairing.hpp"

namespace vtol::sensing {

namespace {
constexpr double kPollPeriod_s = 0.05;      // wake-up period for discovery and shutdown checks
constexpr double kStatusPeriod_s = 1.0;     // ComponentStatus every simulated second
}  // namespace

struct SensingNode::Impl {
  Impl(bus::Participant& p, const SensorConfig& config, const vehicle::VehicleDescription& vehicle, SensingNodeOptions o)
      : participant(p), options(std::move(o)), log(options.id), model(config, vehicle), vehicle_state(p, "VehicleState"),
        actuator_state(p, "ActuatorState"), setpoint(p, "ControlSetpoint"), sim_step(p, "SimStep"), sensor_data(p, "SensorData"),
        signal_frame(p, "SignalFrame"), status(p, "ComponentStatus"), waitset(p) {
    waitset.attach(vehicle_state);
    waitset.attach(actuator_state);
    waitset.attach(setpoint);
    waitset.attach(sim_step);
  }

  // A step's truth, complete once both samples of one step are in.
  struct Truth {
    vtol_msg_VehicleState vehicle{};
    vtol_msg_ActuatorState actuators{};
  };

  bus::Participant& participant;
  const SensingNodeOptions options;
  Log log;
  SensorModel model;
  bus::Reader<vtol_msg_VehicleState> vehicle_state;
  bus::Reader<vtol_msg_ActuatorState> actuator_state;
  bus::Reader<vtol_msg_ControlSetpoint> setpoint;
  bus::Reader<vtol_msg_SimStep> sim_step;
  bus::Writer<vtol_msg_SensorData> sensor_data;
  bus::Writer<vtol_msg_SignalFrame> signal_frame;
  bus::Writer<vtol_msg_ComponentStatus> status;
  // Made only once the plant's writers are matched: the plant waits for this writer before
  // step 0, so by then sensing can hear the plant.
  std::optional<bus::StepAcknowledger> ack;
  bus::WaitSet waitset;

  std::optional<vtol_msg_VehicleState> newest_vehicle;
  std::optional<vtol_msg_ActuatorState> newest_actuators;
  std::optional<Truth> pending;
  bool resend_requested = false;

  bool any_done = false;
  std::uint64_t done_step = 0;
  bool have_output = false;                 // false until a first good truth
  vtol_msg_SensorData last_data{};
  vtol_msg_SignalFrame last_frame{};

  std::optional<CommandedSetpoint> commanded;
  std::optional<std::uint64_t> setpoint_step;  // newest setpoint's step, rejected ones too

  std::optional<std::uint64_t> final_step;
  double next_status_time_s = 0.0;
  std::uint64_t rejected_setpoints = 0;
  std::uint64_t late_setpoints = 0;
  std::uint64_t truth_rejected_logged = 0;

  bool plant_matched() const {
    return vehicle_state.status().matched_writers > 0 && actuator_state.status().matched_writers > 0 &&
           sim_step.status().matched_writers > 0 && (!options.expect_setpoints || setpoint.status().matched_writers > 0);
  }

  bool is_new(std::uint64_t step) const { return !any_done || step > done_step; }
  bool is_repeat(std::uint64_t step) const {
    return (any_done && step == done_step) || (pending && pending->vehicle.header.step == step);
  }
  bool setpoint_ready(std::uint64_t step) const {
    return !options.expect_setpoints || step == 0 || (setpoint_step && *setpoint_step + 1 >= step);
  }

  void drain();
  void compute(const Truth& truth);
  void resend();
  void publish_status(vtol_msg_ComponentState state, std::uint64_t step, std::int64_t stamp_ns);
  int run();
};

void SensingNode::Impl::drain() {
  vehicle_state.take_each([&](const vtol_msg_VehicleState& s) {
    if (is_repeat(s.header.step)) resend_requested = true;
    if (is_new(s.header.step)) newest_vehicle = s;
  });
  actuator_state.take_each([&](const vtol_msg_ActuatorState& s) {
    if (is_new(s.header.step)) newest_actuators = s;
  });
  setpoint.take_each([&](const vtol_msg_ControlSetpoint& s) {
    if (!setpoint_step || s.header.step >= *setpoint_step) setpoint_step = s.header.step;
    if (auto sp = from_message(s)) {
      commanded = sp;
    } else {
      ++rejected_setpoints;
      log.warn("ControlSetpoint of step " + std::to_string(s.header.step) + " rejected: non-finite value, attitude outside its range or unknown phase");
    }
  });
  sim_step.take_each([&](const vtol_msg_SimStep& s) {
    if (s.final_step) final_step = s.header.step;
  });
}

void SensingNode::Impl::compute(const Truth& truth) {
  const std::uint64_t step = truth.vehicle.header.step;
  const std::int64_t stamp_ns = truth.vehicle.header.stamp_ns;
  const std::uint64_t rejected_before = model.rejected_inputs();
  const SensorSample& sample = model.update(plant::from_message(truth.vehicle), plant::from_message(truth.actuators));
  const bool rejected = model.rejected_inputs() > rejected_before;
  if (rejected && truth_rejected_logged++ < 10) {
    log.warn("truth of step " + std::to_string(step) + " rejected (non-finite or wrong actuator count): holding the last good sample");
  }
  if (!rejected || have_output) {
    const SignalFrame frame = commanded ? pair_signals(*commanded, sample) : frame_without_setpoint(sample);
    to_message(sample, last_data);
    to_message(frame, last_frame);
    bus::stamp(last_data, step, stamp_ns, options.id);
    bus::stamp(last_frame, step, stamp_ns, options.id);
    sensor_data.write(last_data);
    signal_frame.write(last_frame);
    have_output = true;
  }
  any_done = true;
  done_step = step;
  // Ack even without an output: a plant with nothing valid to measure must not stall here.
  if (ack) ack->ack(step);
  const double time_s = static_cast<double>(stamp_ns) * 1e-9;
  if (time_s + 1e-9 >= next_status_time_s) {
    publish_status(vtol_msg_COMPONENT_RUNNING, step, stamp_ns);
    while (next_status_time_s <= time_s + 1e-9) next_status_time_s += kStatusPeriod_s;
  }
}

void SensingNode::Impl::resend() {
  resend_requested = false;
  if (!any_done) return;
  if (have_output && last_data.header.step == done_step) {
    sensor_data.write(last_data);
    signal_frame.write(last_frame);
  }
  if (ack) ack->ack(done_step);
}

void SensingNode::Impl::publish_status(vtol_msg_ComponentState state, std::uint64_t step, std::int64_t stamp_ns) {
  vtol_msg_ComponentStatus s{};
  bus::stamp(s, step, stamp_ns, options.id);
  std::snprintf(s.component, sizeof s.component, "%s", options.id.c_str());
  const std::uint64_t rejected_truth = model.rejected_inputs();
  s.rejected_samples = rejected_truth + rejected_setpoints;
  s.clamped_samples = 0;
  s.deadline_misses = late_setpoints;
  s.state = state;
  if (state == vtol_msg_COMPONENT_RUNNING && s.rejected_samples > 0) s.state = vtol_msg_COMPONENT_DEGRADED;
  std::snprintf(s.message, sizeof s.message,
                "rejected %" PRIu64 " truth, %" PRIu64 " setpoints; %" PRIu64 " steps without the previous setpoint", rejected_truth,
                rejected_setpoints, late_setpoints);
  status.write(s);
}

int SensingNode::Impl::run() {
  while (!ShutdownSignal::requested()) {
    waitset.wait(kPollPeriod_s);
    if (!ack && plant_matched()) {
      ack.emplace(participant, options.lockstep_id);
      log.info("matched the plant; acknowledging as '" + options.lockstep_id + "'");
    }
    drain();
    if (resend_requested) resend();
    if (newest_vehicle && newest_actuators && newest_vehicle->header.step == newest_actuators->header.step &&
        is_new(newest_vehicle->header.step) && !(pending && pending->vehicle.header.step == newest_vehicle->header.step)) {
      if (pending) {
        // A newer truth overtook the one waiting for its setpoint (realtime): compute it now.
        ++late_setpoints;
        compute(*pending);
      }
      pending = Truth{*newest_vehicle, *newest_actuators};
    }
    if (pending && setpoint_ready(pending->vehicle.header.step)) {
      compute(*pending);
      pending.reset();
    }
    if (final_step && ((any_done && done_step >= *final_step) || sim_step.status().matched_writers == 0)) break;
  }
  publish_status(vtol_msg_COMPONENT_STOPPING, done_step, last_data.header.stamp_ns);
  log.info("stopped after step " + std::to_string(done_step) + (final_step ? " (final)" : ""));
  return 0;
}

SensingNode::SensingNode(bus::Participant& participant, const SensorConfig& config, const vehicle::VehicleDescription& vehicle,
                         SensingNodeOptions options)
    : impl_(std::make_unique<Impl>(participant, config, vehicle, std::move(options))) {}

SensingNode::~SensingNode() = default;

int SensingNode::run() { return impl_->run(); }

}  // namespace vtol::sensing
