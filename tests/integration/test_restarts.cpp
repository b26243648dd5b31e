// Supervision end to end (deploy/run.sh, realtime and lockstep, the whole stack as processes): a
// component killed with SIGKILL in flight is restarted by the supervisor and regains what it
// needs (the allocator the fault set, transient-local FaultReports: no crash, and in lockstep
// every bound kept; the controller the mission progress, its state file: the mission is flown
// to its end); summary.json's `restarts` reports the gap. And SIGTERM to run.sh leaves
// nothing running.
//
// Each test fails without the supervision it checks: with config/deploy/no_restarts.yaml the
// plant's command-loss failsafe stops the rotors 1 s after the death and the vehicle falls
// (realtime), or the plant gives up waiting for the dead component (lockstep).
#include <gtest/gtest.h>

#include <signal.h>

#include <filesystem>
#include <optional>
#include <regex>
#include <thread>

#include "main_job_support.hpp"

using namespace std::chrono_literals;
using vtol::testing::ChildProcess;
using vtol::testing::json_value;
using vtol::testing::read_file;

namespace {

struct Restart {
  std::string component, gap_of;
  double time_s = 0.0;
  double gap_s = -1.0;  // -1: null
};

std::vector<Restart> restarts_in(const std::string& summary) {
  std::vector<Restart> out;
  const std::regex entry(R"re(\{"component": "([^"]+)", "time_s": ([^,]+), "gap_s": ([^,]+), "gap_of": "([^"]+)"\})re");
  for (auto it = std::sregex_iterator(summary.begin(), summary.end(), entry); it != std::sregex_iterator(); ++it) {
    Restart r;
    r.component = (*it)[1];
    r.time_s = std::stod((*it)[2]);
    r.gap_s = (*it)[3] == "null" ? -1.0 : std::stod((*it)[3]);
    r.gap_of = (*it)[4];
    out.push_back(r);
  }
  return out;
}

class Restarts : public ::testing::Test {
 protected:

  // Flies hover_motor_loss (known; the motor lost at 5 s), realtime or in lockstep, and kills
  // `binary` (only the process whose command line has `argument`, when given) with SIGKILL
  // when the judge reports t = 10 s. Returns the summary.
  std::string fly_and_kill(const std::string& binary, bool realtime, const std::string& argument = "") {
    realtime_ = realtime;
    int killed = -1;
    const std::vector<std::string> mode = realtime ? std::vector<std::string>{"--realtime"} : std::vector<std::string>{};
    const int rc = vtol::testing::run_main_job("hover_motor_loss", "known", out_, mode,
                                               [&](const std::string& line, ChildProcess&) {
                                                 if (killed < 0 && line.rfind("t   10.0 s", 0) == 0) {
                                                   killed = argument.empty() ? vtol::testing::kill_on_my_domain(binary)
                                                                             : kill_the_one_with(binary, argument);
                                                 }
                                               });
    EXPECT_EQ(killed, 1) << binary << " was not killed once at t = 10 s";
    job_rc_ = rc;
    return read_file(out_ + "/hover_motor_loss/known/summary.json");
  }

  // `component`'s log from run.sh's first restart marker on (the new instance's lines);
  // empty without the marker.
  std::string log_after_restart(const std::string& component, const std::string& knowledge = "known") const {
    const std::string log = read_file(out_ + "/hover_motor_loss/" + knowledge + "/logs/" + component + ".log");
    const auto marker = log.find("--- run.sh supervision: restart 1 ---");
    return marker == std::string::npos ? std::string() : log.substr(marker);
  }

  // SIGKILL to the process of `binary` on this test's domain whose arguments include
  // `argument`; 1 when it was found and killed.
  static int kill_the_one_with(const std::string& binary, const std::string& argument) {
    for (int pid : vtol::testing::pids_on_my_domain(binary)) {
      std::string cmdline = read_file("/proc/" + std::to_string(pid) + "/cmdline");
      for (char& c : cmdline) c = c == '\0' ? ' ' : c;
      if ((cmdline + " ").find(" " + argument + " ") != std::string::npos) return ::kill(pid, SIGKILL) == 0 ? 1 : 0;
    }
    return 0;
  }

  // The plant's longest command loss, from its last log line ("ActuatorCommands lost N
  // time(s), longest X s, ..."); nothing when it logged no loss.
  std::optional<double> longest_command_loss_in_plant_log() const {
    const std::string log = read_file(out_ + "/hover_motor_loss/known/logs/plant.log");
    static const std::regex line(R"re(ActuatorCommands lost [0-9]+ time\(s\), longest ([0-9.]+) s)re");
    std::smatch m;
    if (!std::regex_search(log, m, line)) return std::nullopt;
    return std::stod(m[1]);
  }

  // The one restart the summary reports: `component`'s, its death at ~10 s. Realtime: a gap
  // in the commands shorter than the plant's 1 s hold. Lockstep: the plant waits for the
  // commands (they never go stale in plant time), so the gap is in the component's own
  // status, to its 1 s status period: from its last status before (9 or 10 s) to its first
  // after the restart.
  void expect_one_restart(const std::string& summary, const std::string& component) {
    const std::vector<Restart> restarts = restarts_in(summary);
    ASSERT_EQ(restarts.size(), 1u) << summary;
    const Restart& r = restarts[0];
    EXPECT_EQ(r.component, component) << summary;
    // Realtime: a dead allocator or controller stops the commands (the controller's setpoint
    // triggers the allocator). When the plant went without fresh commands for longer than
    // the 0.1 s deadline (its command age, which the judge reads with its VehicleState) the
    // gap is that command gap, and the plant's own log says the same; a restart quicker than
    // that (0.08 s measured on a quiet machine) is judged by the component's own status gap,
    // to the 1 s status period, and the plant logged no loss.
    const bool command_gap = r.gap_of == "ActuatorCommand";
    if (!realtime_ || !command_gap) {
      EXPECT_EQ(r.gap_of, "ComponentStatus") << summary;
    }
    if (realtime_) {
      const std::optional<double> plant_longest_s = longest_command_loss_in_plant_log();
      EXPECT_EQ(command_gap, plant_longest_s.has_value()) << "the judge and the plant disagree on a command loss: " << summary;
      if (command_gap && plant_longest_s) {
        EXPECT_LE(r.gap_s, *plant_longest_s + 0.02) << "longer than the plant's longest loss: " << summary;
      }
    }
    EXPECT_GT(r.time_s, realtime_ ? (command_gap ? 9.9 : 8.9) : 8.9) << summary;
    EXPECT_LT(r.time_s, 10.5) << summary;
    if (realtime_ && command_gap) {
      EXPECT_GT(r.gap_s, 0.1) << "a command gap within the deadline? " << summary;
      EXPECT_LT(r.gap_s, 1.0) << "the plant's failsafe took over: " << summary;
    } else {
      // At most the 1 s status period plus one control step: killed in the step its status
      // was due, before writing it, the new instance's first status is of the step after
      // (1.004 s seen on the CI machine).
      EXPECT_GT(r.gap_s, 0.0) << summary;
      EXPECT_LE(r.gap_s, 1.0 + 0.004 + 1e-6) << summary;
    }
    const std::string log = read_file(out_ + "/hover_motor_loss/known/logs/supervision.log");
    EXPECT_NE(log.find(component + " died (killed by signal 9); restart 1 of"), std::string::npos) << log;
    EXPECT_NE(log.find(component + " restarted"), std::string::npos) << log;
  }

  void expect_allocator_restart_keeps_the_hover(bool realtime) {
    const std::string summary = fly_and_kill("vtol-allocator", realtime);
    ASSERT_FALSE(summary.empty()) << "no summary";
    EXPECT_EQ(json_value(summary, "crashed"), "false") << summary;
    // Within every bound in lockstep. Realtime, the plant flies the held command through the
    // gap (0.6-1.0 s measured on this 2-core machine under load): that alone cost 9-26 deg of
    // attitude error after the motor loss, so the bounds are asserted in lockstep only
    // (docs/DEPLOYMENT.md, "Supervision and restarts").
    if (!realtime) {
      EXPECT_EQ(job_rc_, 0) << "the main job did not pass";
      EXPECT_EQ(json_value(summary, "passed"), "true") << summary;
    }
    expect_one_restart(summary, "allocator");
    // The restarted allocator solved without the lost motor from its first step: it took its
    // predecessor's fault set over (state/allocator_state.yaml), and heard the FaultReport
    // of 5 s again (transient local), which changed nothing.
    const std::string restarted = log_after_restart("allocator");
    ASSERT_FALSE(restarted.empty()) << "no restart marker in the allocator's log";
    EXPECT_NE(restarted.find("restarted: continuing from the command and the fault set (1 fault(s))"), std::string::npos)
        << "the restarted allocator did not take the fault set over:\n" << restarted;
    EXPECT_NE(restarted.find("FaultReports heard by source: scenario 1"), std::string::npos)
        << "the restarted allocator never heard the scenario's report:\n" << restarted;
  }

  void expect_controller_restart_flies_the_mission(bool realtime) {
    const std::string summary = fly_and_kill("vtol-controller", realtime);
    ASSERT_FALSE(summary.empty()) << "no summary";
    // The restarted controller continued the 22 s hold (mission progress) instead of starting
    // it again at 10 s: the 6 m leg at 22 s was flown and ended on its waypoint. Started
    // again, the leg would begin at ~32 s, after the 30 s run (final position error ~6 m).
    // (Realtime flights end within ~1.5 m of it on this machine: 3 m there, 1 m in lockstep.)
    EXPECT_EQ(json_value(summary, "crashed"), "false") << summary;
    EXPECT_LT(std::stod(json_value(summary, "final_position_error_m")), realtime ? 3.0 : 1.0) << summary;
    EXPECT_LT(std::stod(json_value(summary, "altitude_loss_m")), 1.0) << summary;
    // The restarted controller took over what the dead one had learnt (its integrators and
    // navigation estimate, state/controller_mission.yaml): in lockstep the flight is within
    // every bound, as unkilled (before, started from zero, it missed the attitude bound with
    // ~23 deg). Realtime the held command through the gap is the machine's share, as for the
    // allocator: the bounds are asserted in lockstep only.
    if (!realtime) {
      EXPECT_EQ(job_rc_, 0) << "the main job did not pass";
      EXPECT_EQ(json_value(summary, "passed"), "true") << summary;
    }
    expect_one_restart(summary, "controller");
    const std::string log = read_file(out_ + "/hover_motor_loss/known/logs/controller.log");
    EXPECT_NE(log.find("mission resumed"), std::string::npos) << log;
    EXPECT_NE(log.find("integrators and navigation estimate taken over"), std::string::npos) << log;
  }

  vtol::testing::MainJobRun run_{"vtol_restarts"};
  const std::string& out_ = run_.out;
  bool realtime_ = true;
  int job_rc_ = -1;
};

TEST_F(Restarts, AnAllocatorKilledAfterTheFailureIsRestartedKnowingTheFaultAndTheHoverHolds) {
  expect_allocator_restart_keeps_the_hover(true);
}

TEST_F(Restarts, InLockstepAnAllocatorKilledAfterTheFailureIsRestartedKnowingTheFault) {
  expect_allocator_restart_keeps_the_hover(false);
}

TEST_F(Restarts, AControllerKilledAfterTheFailureIsRestartedAndFliesTheRestOfTheMission) {
  expect_controller_restart_flies_the_mission(true);
}

TEST_F(Restarts, InLockstepAControllerKilledAfterTheFailureIsRestartedAndFliesTheRestOfTheMission) {
  expect_controller_restart_flies_the_mission(false);
}

TEST_F(Restarts, InLockstepAnIdentifierKilledBeforeItsReportIsRestartedAndNamesTheFailure) {
  // Identified: nobody tells the allocator. The identifier is killed at the start, before
  // the motor loss at 5 s; the restarted one starts from scratch and still names the motor.
  realtime_ = false;
  int killed = -1;
  const int rc = vtol::testing::run_main_job("hover_motor_loss", "identified", out_, {},
                                             [&](const std::string& line, ChildProcess&) {
                                               if (killed < 0 && line.rfind("t    0.0 s", 0) == 0) {
                                                 killed = vtol::testing::kill_on_my_domain("vtol-identifier");
                                               }
                                             });
  EXPECT_EQ(killed, 1);
  EXPECT_EQ(rc, 0);
  const std::string summary = read_file(out_ + "/hover_motor_loss/identified/summary.json");
  ASSERT_FALSE(summary.empty()) << "no summary";
  EXPECT_EQ(json_value(summary, "passed"), "true") << summary;
  EXPECT_EQ(json_value(summary, "identified_correctly"), "true") << summary;
  const std::vector<Restart> restarts = restarts_in(summary);
  ASSERT_EQ(restarts.size(), 1u) << summary;
  EXPECT_EQ(restarts[0].component, "identifier") << summary;
  EXPECT_LT(restarts[0].time_s, 5.0) << "died before the failure: " << summary;
}

// Realtime, the identifier and a detector are off the command path: the gap the judge finds
// is in their own status, not in the commands, and each is back within its back-off and a
// start. Their flights are as unkilled (measured by hand, docs/DEPLOYMENT.md); asserted here,
// as for the allocator and the controller, what a loaded 2-core machine cannot take away:
// no crash, the restart reported and what the new instance did.
TEST_F(Restarts, AnIdentifierKilledBeforeItsReportIsRestartedAndNamesTheFailure) {
  int killed = -1;
  vtol::testing::run_main_job("hover_motor_loss", "identified", out_, {"--realtime"},
                              [&](const std::string& line, ChildProcess&) {
                                if (killed < 0 && line.rfind("t    0.0 s", 0) == 0) {
                                  killed = vtol::testing::kill_on_my_domain("vtol-identifier");
                                }
                              });
  EXPECT_EQ(killed, 1);
  const std::string dir = out_ + "/hover_motor_loss/identified";
  const std::string summary = read_file(dir + "/summary.json");
  ASSERT_FALSE(summary.empty()) << "no summary";
  EXPECT_EQ(json_value(summary, "crashed"), "false") << summary;
  EXPECT_EQ(json_value(summary, "identified_correctly"), "true") << summary;
  EXPECT_EQ(json_value(summary, "false_reports"), "0") << summary;
  const std::vector<Restart> restarts = restarts_in(summary);
  ASSERT_EQ(restarts.size(), 1u) << summary;
  EXPECT_EQ(restarts[0].component, "identifier") << summary;
  EXPECT_EQ(restarts[0].gap_of, "ComponentStatus") << summary;
  EXPECT_LT(restarts[0].time_s, 5.0) << "died before the failure: " << summary;
  EXPECT_LT(restarts[0].gap_s, 0.5 + 1.0 + 1.0) << "its back-off, a start and a status period: " << summary;
  const std::string restarted = log_after_restart("identifier", "identified");
  EXPECT_NE(restarted.find("rotor_front_right loss"), std::string::npos) << "the new instance named nothing:\n" << restarted;
}

TEST_F(Restarts, ADetectorKilledAfterTheFailureIsRestartedAndRunsItsPairToTheEnd) {
  const std::string summary = fly_and_kill("vtol-detector", true, "detector_roll");
  ASSERT_FALSE(summary.empty()) << "no summary";
  EXPECT_EQ(json_value(summary, "crashed"), "false") << summary;
  const std::vector<Restart> restarts = restarts_in(summary);
  ASSERT_EQ(restarts.size(), 1u) << summary;
  EXPECT_EQ(restarts[0].component, "detector_roll") << summary;
  EXPECT_EQ(restarts[0].gap_of, "ComponentStatus") << summary;
  EXPECT_GT(restarts[0].time_s, 8.9) << summary;
  EXPECT_LT(restarts[0].time_s, 10.5) << summary;
  EXPECT_LT(restarts[0].gap_s, 0.5 + 1.0 + 1.0) << "its back-off, a start and a status period: " << summary;
  // The new instance ran the pair to the end of the flight.
  const std::string restarted = log_after_restart("detector_roll");
  ASSERT_FALSE(restarted.empty()) << "no restart marker in the detector's log";
  EXPECT_NE(restarted.find("stopped after step"), std::string::npos) << restarted;
}

// Identified without actuator feedback: the identifier is killed after its report (10 s),
// then the allocator (15 s). The restarted identifier takes its fault set over from the
// run's state/ and reports it again, so an allocator that joins later hears it (transient-
// local history of the live writer); the restarted allocator takes over its predecessor's
// fault set and last command (state/allocator_state.yaml), the only record of where the
// actuators were left without feedback. The flight is as unkilled (9.16 deg, recovery
// 0.98 s). Before, the restarted allocator started from the four-rotor trim, flew on the
// dead rotor until the new identifier named it again 0.09 s later, and the run missed its
// recovery-time bound (11.3 s against 3; 10.7 s with the identifier's set kept but not the
// allocator's command).
TEST_F(Restarts, InLockstepAnIdentifierKilledAfterItsReportKeepsItForAnAllocatorRestartedLater) {
  realtime_ = false;
  std::vector<std::string> killed;
  const int rc = vtol::testing::run_main_job(
      "hover_motor_loss", "identified", out_, {"--sensors", "config/sensing/no_actuator_feedback.yaml"},
      [&](const std::string& line, ChildProcess&) {
        if (killed.empty() && line.rfind("t   10.0 s", 0) == 0 && vtol::testing::kill_on_my_domain("vtol-identifier") == 1) {
          killed.push_back("identifier");
        }
        if (killed.size() == 1 && line.rfind("t   15.0 s", 0) == 0 && vtol::testing::kill_on_my_domain("vtol-allocator") == 1) {
          killed.push_back("allocator");
        }
      });
  ASSERT_EQ(killed.size(), 2u) << "not both killed";
  const std::string dir = out_ + "/hover_motor_loss/identified";
  const std::string summary = read_file(dir + "/summary.json");
  ASSERT_FALSE(summary.empty()) << "no summary";
  EXPECT_EQ(rc, 0) << "the main job did not pass";
  EXPECT_EQ(json_value(summary, "passed"), "true") << summary;
  EXPECT_EQ(json_value(summary, "identified_correctly"), "true") << summary;
  EXPECT_EQ(json_value(summary, "false_reports"), "0") << summary;
  const std::vector<Restart> restarts = restarts_in(summary);
  ASSERT_EQ(restarts.size(), 2u) << summary;
  EXPECT_EQ(restarts[0].component, "identifier") << summary;
  EXPECT_EQ(restarts[1].component, "allocator") << summary;
  const std::string restarted = log_after_restart("identifier", "identified");
  ASSERT_FALSE(restarted.empty()) << "no restart marker in the identifier's log";
  EXPECT_NE(restarted.find("restarted: fault set taken over from"), std::string::npos) << restarted;
  EXPECT_NE(restarted.find("1 fault(s), last report 2"), std::string::npos) << restarted;
  EXPECT_NE(restarted.find("FaultReport 3 at step"), std::string::npos) << "not reported again:\n" << restarted;
  EXPECT_EQ(restarted.find("FaultReport 4"), std::string::npos) << "named again after the allocator's restart:\n" << restarted;
  // The restarted allocator took its predecessor's fault set and command over, and heard
  // the restarted identifier's report again (its writer's transient-local history).
  const std::string allocator = log_after_restart("allocator", "identified");
  ASSERT_FALSE(allocator.empty()) << "no restart marker in the allocator's log";
  EXPECT_NE(allocator.find("restarted: continuing from the command and the fault set (1 fault(s))"), std::string::npos)
      << allocator;
  EXPECT_NE(allocator.find("FaultReports heard by source: identifier 1"), std::string::npos) << allocator;
}

// One of the detector processes (the roll pair's) killed after the motor loss: the
// supervisor restarts it, the plant waits for its step (it is a lockstep component) and the
// new instance rejoins the step from its first frame on, re-fitting its model from scratch;
// the flight is as unkilled.
TEST_F(Restarts, InLockstepADetectorKilledAfterTheFailureIsRestartedAndRejoinsTheStep) {
  const std::string summary = fly_and_kill("vtol-detector", false, "detector_roll");
  ASSERT_FALSE(summary.empty()) << "no summary";
  EXPECT_EQ(job_rc_, 0) << "the main job did not pass";
  EXPECT_EQ(json_value(summary, "passed"), "true") << summary;
  expect_one_restart(summary, "detector_roll");
  const std::string restarted = log_after_restart("detector_roll");
  ASSERT_FALSE(restarted.empty()) << "no restart marker in the detector's log";
  // The new instance stepped to the plant's last step (7500: 30 s at 250 Hz), never dropped.
  EXPECT_NE(restarted.find("stopped after step 7500"), std::string::npos) << restarted;
  const std::string plant_log = read_file(out_ + "/hover_motor_loss/known/logs/plant.log");
  EXPECT_EQ(plant_log.find("detector_roll is gone"), std::string::npos) << plant_log;
}

// The detector processes the shipped detection file hosts (deploy/run.sh starts one per entry).
std::size_t configured_detector_processes() {
  ChildProcess list({vtol::testing::bin_path("vtol-detector"), "--config", "config/detection/tiltrotor.yaml", "--list-processes"});
  std::size_t count = 0;
  while (list.read_line(10s)) ++count;
  return count;
}

// Every detector process killed at once (as a host-wide kill or an OOM would): each death is
// seen and each one restarted after its own back-off. The supervisor's `wait -n` used to
// report one of children that die together and drop the rest: 1 of the 10 was restarted,
// the other 9 stayed dead unlogged (and in lockstep the plant then dropped them from its step).
TEST_F(Restarts, InLockstepEveryDetectorKilledAtOnceIsRestarted) {
  const std::size_t detectors = configured_detector_processes();
  ASSERT_GE(detectors, 2u) << "the detection file hosts fewer than two detector processes";
  int killed = -1;
  const int rc = vtol::testing::run_main_job("hover_motor_loss", "known", out_, {},
                                             [&](const std::string& line, ChildProcess&) {
                                               if (killed < 0 && line.rfind("t   10.0 s", 0) == 0) {
                                                 killed = vtol::testing::kill_on_my_domain("vtol-detector");
                                               }
                                             });
  ASSERT_EQ(killed, static_cast<int>(detectors)) << "the detector processes were not all found";
  EXPECT_EQ(rc, 0) << "the main job did not pass";
  const std::string summary = read_file(out_ + "/hover_motor_loss/known/summary.json");
  ASSERT_FALSE(summary.empty()) << "no summary";
  EXPECT_EQ(json_value(summary, "passed"), "true") << summary;
  const std::vector<Restart> restarts = restarts_in(summary);
  EXPECT_EQ(restarts.size(), detectors) << summary;
  for (const Restart& r : restarts) EXPECT_EQ(r.component.rfind("detector_", 0), 0u) << summary;
  const std::string log = read_file(out_ + "/hover_motor_loss/known/logs/supervision.log");
  std::size_t deaths = 0, relaunches = 0;
  for (std::size_t at = log.find("died (killed by signal 9); restart 1 of"); at != std::string::npos;
       at = log.find("died (killed by signal 9); restart 1 of", at + 1)) {
    ++deaths;
  }
  for (std::size_t at = log.find(" restarted (pid "); at != std::string::npos; at = log.find(" restarted (pid ", at + 1)) ++relaunches;
  EXPECT_EQ(deaths, detectors) << log;
  EXPECT_EQ(relaunches, detectors) << log;
  const std::string plant_log = read_file(out_ + "/hover_motor_loss/known/logs/plant.log");
  EXPECT_EQ(plant_log.find(" is gone"), std::string::npos) << "the plant dropped a detector from its step:\n" << plant_log;
}

TEST_F(Restarts, SigtermToTheMainJobStopsEveryChild) {
  bool signalled = false;
  const int rc = vtol::testing::run_main_job("hover_nominal", "known", out_, {},
                                             [&](const std::string& line, ChildProcess& job) {
                                               if (!signalled && line.rfind("t    5.0 s", 0) == 0) {
                                                 signalled = true;
                                                 job.signal(SIGTERM);
                                               }
                                             });
  ASSERT_TRUE(signalled) << "the flight never reached 5 s";
  EXPECT_EQ(rc, 143) << "run.sh should exit 128+SIGTERM";
  std::this_thread::sleep_for(200ms);
  const std::vector<int> left = vtol::testing::pids_on_my_domain("");
  EXPECT_TRUE(left.empty()) << left.size() << " process(es) of the run still running, e.g. pid " << (left.empty() ? 0 : left[0]);
  for (int pid : left) ::kill(pid, SIGKILL);
}

}  // namespace
