// vtol-plant as a real process over real DDS, with this test as its only lockstep component:
// hover trim held in lockstep, a NaN command rejected and counted, a FaultInjection
// taking a motor out, a lost ack re-sent and a silent component given up on, realtime
// pacing, SIGTERM, and bad files or flags exiting 2 with the field named.
#include <signal.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>

#include "plant_process_support.hpp"
#include "vtol/common/endpoint.hpp"

namespace vtol::sim::test {
namespace {

using Clock = std::chrono::steady_clock;

class PlantProcess : public PlantProcessTest {
 protected:
  std::unique_ptr<ChildProcess> start_plant(std::vector<std::string> args) {
    auto plant = start_logged("vtol-plant", args);
    EXPECT_TRUE(read_until(*plant, "ready", 15s, &log)) << "vtol-plant did not start";
    return plant;
  }
  bool log_has(const std::string& text) const {
    for (const auto& l : log) {
      if (l.find(text) != std::string::npos) return true;
    }
    return false;
  }
  // Keeps reading the plant's log until it exits; returns its exit code.
  std::optional<int> finish(ChildProcess& plant, std::chrono::milliseconds timeout = 15s) {
    while (auto line = plant.read_line(timeout)) log.push_back(*line);
    return plant.wait(timeout);
  }
  std::optional<vtol_msg_ComponentStatus> last_status(bus::Reader<vtol_msg_ComponentStatus>& reader) {
    std::optional<vtol_msg_ComponentStatus> last;
    reader.take_each([&](const vtol_msg_ComponentStatus& s) {
      if (std::string(s.component) == "plant") last = s;
    });
    return last;
  }
  std::vector<std::string> log;
};

TEST_F(PlantProcess, HoldsHoverAltitudeOnTrimCommandsInLockstep) {
  // Starts at 10 m with the rotors at 90 % of the hover trim: left alone it would sink at
  // 0.1 g (2 m in 2 s); the commanded trim takes over from step 0 and holds it.
  const std::vector<double> trim = hover_trim_command();
  const std::string scenario = ::testing::TempDir() + "/under_trim_" + std::to_string(getpid()) + ".yaml";
  {
    std::ofstream yaml(scenario);
    yaml.precision(17);
    yaml << "name: under_trim\nseed: 1\nduration_s: 2\ninitial:\n  position_ned_m: [0, 0, -10]\n  actuators:\n";
    for (int i = 0; i < tiltrotor().actuator_count(); ++i) {
      const bool rotor = tiltrotor().actuators[i].kind == vehicle::ActuatorKind::kRotorThrust;
      yaml << "    " << tiltrotor().actuators[i].name << ": " << (rotor ? 0.9 : 1.0) * trim[i] << "\n";
    }
  }
  testing::LockstepCommander commander(*participant);
  auto plant = start_plant({"--scenario", scenario, "--lockstep", "commander"});
  ASSERT_TRUE(commander.wait_for_plant(10.0));
  // 2 s at 250 Hz: steps 0..500, each answered once, the last one final.
  EXPECT_EQ(fly(commander, [&](std::uint64_t) { return trim; }), 501);
  EXPECT_EQ(finish(*plant), 0);
  commander.drain_truth();

  const auto& states = commander.vehicle_states();
  ASSERT_GT(states.size(), 400u) << "best-effort truth mostly lost";
  double worst_altitude_error_m = 0.0;
  for (const auto& s : states) {
    EXPECT_EQ(s.header.stamp_ns, static_cast<std::int64_t>(s.header.step) * 4000000);
    worst_altitude_error_m = std::max(worst_altitude_error_m, std::abs(-s.position_ned_m[2] - 10.0));
  }
  EXPECT_LT(worst_altitude_error_m, 0.05);
  EXPECT_EQ(states.back().header.step, 500u);
  const auto& actuators = commander.actuator_states().back();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(actuators.value[i], trim[i], 1e-6 * trim[i]);
  // The plant's account of what drove the actuators to step k: in lockstep command k-1.
  for (const auto& a : commander.actuator_states()) {
    EXPECT_EQ(a.applied_command_known, a.header.step > 0) << a.header.step;
    if (a.header.step > 0) EXPECT_EQ(a.applied_command_step, a.header.step - 1);
  }
}

TEST_F(PlantProcess, NanCommandIsRejectedCountedAndNeverReachesTheState) {
  testing::LockstepCommander commander(*participant);
  bus::Reader<vtol_msg_ComponentStatus> status(*participant, "ComponentStatus");
  auto plant = start_plant({"--scenario", "config/sim/hover.yaml", "--lockstep", "commander", "--duration", "1"});
  ASSERT_TRUE(commander.wait_for_plant(10.0));
  const std::vector<double> trim = hover_trim_command();
  const int nan_rotor = 1;
  EXPECT_EQ(fly(commander,
                [&](std::uint64_t step) {
                  std::vector<double> u = trim;
                  if (step >= 20 && step < 30) u[nan_rotor] = std::numeric_limits<double>::quiet_NaN();
                  if (step >= 200) u[2] = 1e6;  // far beyond the rotor: clamped, counted
                  return u;
                }),
            251);
  EXPECT_EQ(finish(*plant), 0);
  commander.drain_truth();

  // The rejected values kept the rotor at its previous (trim) command: its thrust never moved.
  double clamped_rotor_thrust_n = 0.0;
  for (const auto& a : commander.actuator_states()) {
    ASSERT_TRUE(std::isfinite(a.value[nan_rotor]));
    EXPECT_NEAR(a.value[nan_rotor], trim[nan_rotor], 1e-6 * trim[nan_rotor]) << "step " << a.header.step;
    if (a.header.step == 250) clamped_rotor_thrust_n = a.value[2];
  }
  // The clamped command did reach its rotor: spun up towards its maximum thrust.
  EXPECT_GT(clamped_rotor_thrust_n, 0.9 * tiltrotor().rotors[2].max_thrust_n);
  for (const auto& s : commander.vehicle_states()) {
    for (double x : s.position_ned_m) ASSERT_TRUE(std::isfinite(x));
    for (double x : s.attitude_q_wxyz) ASSERT_TRUE(std::isfinite(x));
  }
  const auto final_status = last_status(status);
  ASSERT_TRUE(final_status);
  EXPECT_EQ(final_status->rejected_samples, 10u);
  EXPECT_EQ(final_status->clamped_samples, 50u);  // steps 200..249 (the final step 250 takes none)
  EXPECT_EQ(final_status->state, vtol_msg_COMPONENT_STOPPING);
  EXPECT_TRUE(log_has("NaN/Inf values rejected"));
}

TEST_F(PlantProcess, FaultInjectionStopsThatMotorAndBadInjectionsAreRefused) {
  bus::Writer<vtol_msg_FaultInjection> injector(*participant, "FaultInjection");
  auto inject = [&](int actuator, vtol_msg_FaultKind kind, double value, double at_time_s) {
    vtol_msg_FaultInjection f{};
    bus::stamp(f, 0, 0, "test");
    f.actuator = actuator;
    f.kind = kind;
    f.value = value;
    f.at_time_s = at_time_s;
    injector.write(f);
  };
  const int lost = 0;
  const double onset_s = 0.4;
  // Written before the plant exists: transient-local history brings them to it.
  inject(lost, vtol_msg_FAULT_LOSS, 0.0, onset_s);
  inject(40, vtol_msg_FAULT_LOSS, 0.0, 0.2);                           // no such actuator
  inject(tiltrotor().tilt_index(1), vtol_msg_FAULT_LOSS, 0.5, 0.2);    // a servo cannot lose thrust
  inject(tiltrotor().actuator_index("elevator"), vtol_msg_FAULT_LOCK, 3.0, 0.2);  // beyond its travel

  testing::LockstepCommander commander(*participant);
  bus::Reader<vtol_msg_ComponentStatus> status(*participant, "ComponentStatus");
  auto plant = start_plant({"--scenario", "config/sim/hover.yaml", "--lockstep", "commander", "--duration", "1"});
  ASSERT_TRUE(commander.wait_for_plant(10.0));
  const std::vector<double> trim = hover_trim_command();
  EXPECT_EQ(fly(commander, [&](std::uint64_t) { return trim; }), 251);
  EXPECT_EQ(finish(*plant), 0);
  commander.drain_truth();

  const double tau_down_s = tiltrotor().rotors[lost].time_constant_down_s;
  int before = 0, after = 0;
  for (const auto& a : commander.actuator_states()) {
    const double t = static_cast<double>(a.header.stamp_ns) * 1e-9;
    if (t < onset_s) {
      ++before;
      EXPECT_NEAR(a.value[lost], trim[lost], 1e-6 * trim[lost]) << "t " << t;
      EXPECT_EQ(a.injected[lost], vtol_msg_FAULT_NONE);
    } else if (t > onset_s + 8.0 * tau_down_s) {
      // Thrust ~ speed^2 decays as exp(-2 t / tau_down): under 0.1 % of trim after 8 tau.
      ++after;
      EXPECT_LT(a.value[lost], 1e-3 * trim[lost]) << "t " << t;
      EXPECT_EQ(a.injected[lost], vtol_msg_FAULT_LOSS);
      EXPECT_GT(a.value[1], 0.5 * trim[1]);  // the other motors still run
    }
  }
  EXPECT_GT(before, 50);
  EXPECT_GT(after, 50);
  const auto final_status = last_status(status);
  ASSERT_TRUE(final_status);
  EXPECT_EQ(final_status->rejected_samples, 3u);
  EXPECT_TRUE(log_has("on actuator 40 rejected: unknown actuator"));
  EXPECT_TRUE(log_has("on " + tiltrotor().actuators[tiltrotor().tilt_index(1)].name + " rejected: a rotor can only lose efficiency"));
  EXPECT_TRUE(log_has("on elevator rejected: value outside the actuator's range"));
}

TEST_F(PlantProcess, ACrashEndsTheRunOneSimulatedSecondLater) {
  // Motors off at 4 m: the touchdown at ~8.9 m/s is far beyond the 3 m/s crash limit.
  const std::string scenario = ::testing::TempDir() + "/drop_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(scenario) << "name: drop\nseed: 1\nduration_s: 30\ninitial:\n  position_ned_m: [0, 0, -4]\n";
  testing::LockstepCommander commander(*participant);
  auto plant = start_plant({"--scenario", scenario, "--lockstep", "commander"});
  ASSERT_TRUE(commander.wait_for_plant(10.0));
  const std::vector<double> off(tiltrotor().actuator_count(), 0.0);
  const long steps = fly(commander, [&](std::uint64_t) { return off; });
  EXPECT_EQ(finish(*plant), 0);
  commander.drain_truth();
  double crash_time_s = -1.0;
  for (const auto& s : commander.vehicle_states()) {
    if (s.crashed && crash_time_s < 0.0) crash_time_s = static_cast<double>(s.header.stamp_ns) * 1e-9;
  }
  ASSERT_GT(crash_time_s, 0.5) << "no crash seen";
  // Final step 1 s after the crash was first published, not at the scenario's 30 s.
  const double end_s = static_cast<double>(steps - 1) * 0.004;
  EXPECT_NEAR(end_s, crash_time_s + 1.0, 0.02);  // a few steps: truth is best effort
  EXPECT_TRUE(log_has("crashed at"));
}

TEST_F(PlantProcess, LostAckIsRecoveredByResendingTheStep) {
  testing::LockstepCommander commander(*participant);
  auto plant = start_plant({"--scenario", "config/sim/hover.yaml", "--lockstep", "commander", "--duration", "0.1"});
  ASSERT_TRUE(commander.wait_for_plant(10.0));
  const std::vector<double> trim = hover_trim_command();
  bool dropped = false, repeated = false;
  std::set<std::uint64_t> answered;
  while (auto s = commander.next_step(10.0)) {
    if (s->step == 3 && !dropped) {
      dropped = true;  // as if this ack were lost: no answer until the plant repeats step 3
      continue;
    }
    if (s->repeated) repeated = true;
    answered.insert(s->step);
    commander.command_and_ack(s->step, trim);
    if (s->final_step) break;
  }
  EXPECT_TRUE(repeated);
  EXPECT_EQ(answered.size(), 26u);  // steps 0..25 of 0.1 s, none skipped
  EXPECT_EQ(finish(*plant), 0);
  EXPECT_TRUE(log_has("step 3: missing commander")) << "the plant must say who is missing";
}

TEST_F(PlantProcess, SilentComponentIsGivenUpOnWithExitOneNamingIt) {
  testing::LockstepCommander commander(*participant);
  auto plant = start_plant({"--scenario", "config/sim/hover.yaml", "--lockstep", "commander", "--lockstep-timeout", "2.5"});
  ASSERT_TRUE(commander.wait_for_plant(10.0));
  const std::vector<double> trim = hover_trim_command();
  while (auto s = commander.next_step(10.0)) {
    if (s->step >= 10) break;  // falls silent at step 10
    commander.command_and_ack(s->step, trim);
  }
  const auto start = Clock::now();
  EXPECT_EQ(finish(*plant, 10s), 1);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 6.0);
  EXPECT_TRUE(log_has("step 10: still missing commander"));
}

TEST_F(PlantProcess, RealtimeModePacesOnTheWallClockAndHoldsTrimWithoutCommands) {
  testing::LockstepCommander observer(*participant, "observer");
  const auto start = Clock::now();
  auto plant = start_plant({"--scenario", "config/sim/hover.yaml", "--mode", "realtime", "--duration", "1"});
  EXPECT_EQ(finish(*plant), 0);
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_GT(wall_s, 0.95);
  observer.drain_truth();
  ASSERT_FALSE(observer.vehicle_states().empty());
  // No command ever came: the initial hover trim is held and the vehicle stays put.
  for (const auto& s : observer.vehicle_states()) EXPECT_LT(std::abs(-s.position_ned_m[2] - 10.0), 0.02);
  for (const auto& a : observer.actuator_states()) EXPECT_FALSE(a.applied_command_known) << "no command was applied";
}

// A realtime plant applies the newest command it holds when a period starts: command k,
// written on hearing step k, drives the period from k+1 to k+2, or from k to k+1 where it
// arrived before the plant stepped on (a plant running late). The state says which (what
// sensing's frame and the identifier pair samples by: command_in_force.hpp): never a
// command written after its period began, never an older one than the state before.
TEST_F(PlantProcess, InRealtimeTheStateNamesTheCommandThatDroveItsPeriod) {
  testing::LockstepCommander commander(*participant, "allocator");
  const std::vector<double> trim = hover_trim_command();
  auto plant = start_plant({"--scenario", "config/sim/hover.yaml", "--mode", "realtime", "--duration", "1"});
  while (const auto step = commander.next_step(3.0)) {
    commander.write_command(step->step, trim);
    if (step->final_step) break;
  }
  EXPECT_EQ(finish(*plant), 0);
  commander.drain_truth();
  int known = 0;
  int late = 0;
  std::uint64_t previous = 0;
  for (const auto& a : commander.actuator_states()) {
    if (!a.applied_command_known) continue;
    ++known;
    EXPECT_LT(a.applied_command_step, a.header.step) << "state " << a.header.step << " names a later command";
    EXPECT_GE(a.applied_command_step, previous) << "state " << a.header.step;
    previous = a.applied_command_step;
    if (a.header.step >= a.applied_command_step + 2) ++late;
  }
  EXPECT_GT(known, 100) << "the plant never said which command it applied";
  EXPECT_GT(late, 0) << "every period driven by the command of its own start: a lockstep account, not a realtime one";
}

TEST_F(PlantProcess, SigtermEndsAPlantWaitingForItsComponentsWithExitZero) {
  auto plant = start_plant({"--scenario", "config/sim/hover.yaml", "--lockstep", "sensing,controller,allocator"});
  plant->signal(SIGTERM);
  EXPECT_EQ(finish(*plant, 5s), 0);
}

TEST_F(PlantProcess, BadScenarioExitsTwoNamingTheField) {
  const std::string path = ::testing::TempDir() + "/bad_scenario_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << "name: bad\nseed: 1\nduration_s: -3\ninitial:\n  trim: hover\n  position_ned_m: [0, 0, -10]\n";
  auto plant = start_logged("vtol-plant", {"--scenario", path});
  EXPECT_TRUE(read_until(*plant, "field 'duration_s'", 10s, &log)) << (log.empty() ? "" : log.back());
  EXPECT_EQ(plant->wait(10s), 2);

  std::ofstream(path) << "name: bad\nseed: 1\nduration_s: 3\ninitial:\n  trim: hover\n  position_ned_m: [0, 0, -10]\n"
                         "faults:\n  - {actuator: rotor_nowhere, kind: loss, efficiency: 0, at_time_s: 1}\n";
  auto unknown = start_logged("vtol-plant", {"--scenario", path});
  EXPECT_TRUE(read_until(*unknown, "faults[0].actuator", 10s, &log)) << (log.empty() ? "" : log.back());
  EXPECT_EQ(unknown->wait(10s), 2);
}

TEST_F(PlantProcess, BadFlagsExitTwo) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {},                                                                      // no --scenario
           {"--scenario", "config/sim/hover.yaml", "--mode", "fast"},
           {"--scenario", "config/sim/hover.yaml", "--lockstep", "sensing,,allocator"},
           {"--scenario", "config/sim/hover.yaml", "--control-rate-hz", "300"},     // does not divide 1 kHz
           {"--scenario", "config/sim/hover.yaml", "--duration", "-1"},
           {"--scenario", "config/sim/no_such_scenario.yaml"}}) {
    ChildProcess plant([&] {
      std::vector<std::string> argv{bin_path("vtol-plant")};
      argv.insert(argv.end(), args.begin(), args.end());
      return argv;
    }());
    EXPECT_EQ(plant.wait(10s), 2) << (args.size() > 2 ? args[2] : "no flags");
  }
}

}  // namespace
}  // namespace vtol::sim::test
