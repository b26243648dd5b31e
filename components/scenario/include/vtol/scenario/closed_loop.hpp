// The whole control path of a scenario in one process, without DDS: what the processes
// do over topics, step for step, so that tuning, tests and the judge run at plant speed.
//
//   plant truth(k) -> SensorModel -> FlightController -> Allocator (+ fault set) -> plant
//                       \------------- ScenarioJudge(truth k, setpoint k, command k)
//
// Per control step k (t_k = k dt): the sensors sample the truth of t_k; the controller
// turns that sample into a wrench and setpoint; the allocator, linearised about the
// measured actuator state (SensorData's rotor-thrust and tilt feedback where fitted, else
// its previous command) at the dynamic pressure of the measured airspeed, turns the
// wrench into 12 commands; the plant
// applies them and integrates to t_k+1. The allocator's unallocated moment (desired minus
// achieved) of step k reaches the controller before step k+1 (its saturation feedback, as
// AllocationStatus k-1 would). Known mode gives the allocator the sim file's
// faults from their onset step on (the FaultReport a scenario process publishes); unaware
// mode never; identified mode gives it what the FaultIdentifier (components/identification)
// names from sample k and the command in force since sample k-1, from step k+1 on (the
// FaultReport a vtol-identifier process publishes for step k, after ActuatorCommand k). The allocator's solve budget runs on a frozen clock, so results do not
// depend on the machine's speed (a run is deterministic); solve times are not measured.
// The detector bank of files.detection watches sensing's SignalFrame of each step (sample k
// paired with setpoint k-1, as the sensing process pairs them), at its configured rate, as
// the detector processes do; its alarms are reported, not acted on.
// Stops at the run duration or at a crash.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vtol/allocation/step_allocator.hpp"
#include "vtol/control/flight_controller.hpp"
#include "vtol/detection/rate_limited_bank.hpp"
#include "vtol/identification/fault_identifier.hpp"
#include "vtol/scenario/scenario_judge.hpp"
#include "vtol/scenario/scenario_setup.hpp"
#include "vtol/sensing/signal_pairing.hpp"
#include "vtol/sensing/sensor_model.hpp"
#include "vtol/sim/tiltrotor_plant.hpp"

namespace vtol::scenario {

enum class FaultKnowledge { kKnown, kUnaware, kIdentified };
const char* to_string(FaultKnowledge knowledge);
// "known", "unaware" or "identified"; anything else is a UsageError.
FaultKnowledge parse_knowledge(const std::string& text);

struct ClosedLoopOptions {
  FaultKnowledge knowledge = FaultKnowledge::kKnown;
  bool record_trace = false;
  bool stop_on_crash = true;
  bool detectors = true;     // fly the detector bank of files.detection
};

// A detector alarm raised or cleared at one step.
struct AlarmChange {
  std::string pair;
  bool raised = false;
  double time_s = 0.0;       // the frame's time
  double onset_s = 0.0;      // raised: the first sample of the run over threshold
};

// One control step of the loop, for plots and checks.
struct TraceRow {
  double time_s = 0.0;
  plant::VehicleTruth truth;
  control::ControllerOutput controller;
  Eigen::Vector3d estimated_position_ned_m = Eigen::Vector3d::Zero();   // the controller's
  Eigen::Vector3d estimated_velocity_ned_mps = Eigen::Vector3d::Zero(); // navigation estimate
  plant::ActuatorValues command = plant::ActuatorValues::Zero();  // allocator output, applied
  plant::ActuatorValues actual = plant::ActuatorValues::Zero();   // actuator truth at t_k
  allocation::SolveOutcome outcome = allocation::SolveOutcome::kOptimal;
  int known_faults = 0;        // faults in the set this step was allocated with
  double attitude_error_deg = 0.0;
};

struct ClosedLoopResult {
  ScenarioSummary summary;
  control::ControllerStatus controller;    // the controller's own view (mission_complete, ...)
  std::array<std::uint64_t, 4> allocation_outcomes{};  // by SolveOutcome
  int steps = 0;
};

class ClosedLoop {
 public:
  ClosedLoop(const ScenarioSetup& setup, const ClosedLoopOptions& options);
  ~ClosedLoop();
  ClosedLoop(const ClosedLoop&) = delete;
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  // One control step; false once the run is over (duration reached, or crashed).
  bool step();
  // Steps to the end and returns the result.
  ClosedLoopResult run();
  ClosedLoopResult result() const;

  double time_s() const;
  const std::vector<TraceRow>& trace() const { return trace_; }
  const ScenarioJudge& judge() const { return judge_; }
  const sim::TiltrotorPlant& plant() const { return *plant_; }
  const control::FlightController& controller() const { return *controller_; }
  // The identifier of identified mode, nullptr in the other modes.
  const identification::FaultIdentifier* identifier() const { return identifier_.get(); }
  // The fault set the allocator is given now.
  const allocation::FaultSet& fault_set() const { return fault_set_; }
  // The alarms raised or cleared by the last step (empty without detectors).
  const std::vector<AlarmChange>& alarm_changes() const { return alarm_changes_; }

 private:
  struct FrozenClock final : allocation::SolveClock {
    std::int64_t now_ns() const override { return 0; }
  };
  void update_fault_knowledge(double time_s);
  void update_identified_faults(const sensing::SensorSample& sample, const allocation::ActuatorVector& command_in_force);
  void watch(const sensing::SensorSample& sample, double time_s);

  const ScenarioSetup& setup_;
  ClosedLoopOptions options_;
  FrozenClock clock_;
  std::unique_ptr<sim::TiltrotorPlant> plant_;
  sensing::SensorModel sensors_;
  std::unique_ptr<control::FlightController> controller_;
  allocation::StepAllocator allocator_;
  ScenarioJudge judge_;
  allocation::FaultSet fault_set_;
  std::unique_ptr<identification::FaultIdentifier> identifier_;
  std::unique_ptr<detection::RateLimitedBank> detectors_;
  std::optional<ControlSetpoint> last_setpoint_;   // the setpoint of step k-1, sensing's pairing
  std::vector<AlarmChange> alarm_changes_;
  SignalFrame frame_;                              // the detectors' frame, reused step to step
  sensing::CommandedActuators commanded_;          // the command of step k-1, as sensing pairs it
  unsigned identified_revision_ = 0;
  int known_faults_ = 0;
  Eigen::Vector3d unallocated_moment_body_nm_ = Eigen::Vector3d::Zero();  // saturation feedback
  std::array<std::uint64_t, 4> outcomes_{};
  int steps_ = 0;
  int total_steps_ = 0;
  bool over_ = false;
  std::vector<TraceRow> trace_;
};

// Flies a scenario file in one call.
ClosedLoopResult fly_scenario(const std::string& scenario_file, FaultKnowledge knowledge);

}  // namespace vtol::scenario
