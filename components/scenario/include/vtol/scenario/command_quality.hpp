// Command quality: how much, how widely and how often at a stop the actuator commands move
// over a phase of a flight, per actuator group (rotors, tilts, surfaces). The judge keeps
// one meter before the failure and replays one after the recovery (summary.json
// `command_quality`, docs/SCENARIOS.md); a servo driven bang-bang at the control rate in
// still air flies, but would not last on an airframe.
//
//   tv_per_s           sum over the group's judged actuators of sum_k |u_k - u_{k-1}|, per
//                      second of the phase (N/s for rotors, rad/s for tilts and surfaces)
//   spread             the largest standard deviation of one command of the group over the
//                      phase (N or rad): the worst actuator, not an average that hides it
//   on_limit_fraction  the largest share of the phase's steps that one actuator of the group
//                      spends within limit_tolerance x its range of a position limit
//
// Actuators outside `judged_mask` (a failed one: its command is the allocator's park, it
// moves nothing) count in none of them. No samples (or one, for tv_per_s): NaN.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "vtol/plant/truth.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::scenario {

enum class ActuatorGroup { kRotors, kTilts, kSurfaces };
constexpr int kActuatorGroupCount = 3;

const char* group_name(ActuatorGroup group);  // "rotors", "tilts", "surfaces"
ActuatorGroup group_of(vehicle::ActuatorKind kind);

struct GroupQuality {
  double tv_per_s;
  double spread;
  double on_limit_fraction;
};

struct PhaseQuality {
  double start_s;  // first and last sample judged (NaN: none)
  double end_s;
  std::array<GroupQuality, kActuatorGroupCount> groups;
};

class CommandQualityMeter {
 public:
  CommandQualityMeter(const std::vector<vehicle::ActuatorInfo>& actuators, double limit_tolerance_fraction);

  // One control step; samples are one step apart and in time order.
  void add(double time_s, const plant::ActuatorValues& command, std::uint32_t judged_mask);
  PhaseQuality result() const;
  int samples() const { return samples_; }

 private:
  struct Moments {
    double total_variation = 0.0;
    int count = 0;  // Welford's running mean and squared deviations
    double mean = 0.0;
    double m2 = 0.0;
    int on_limit = 0;
  };
  std::vector<vehicle::ActuatorInfo> actuators_;
  double limit_tolerance_fraction_;
  std::vector<Moments> moments_;
  plant::ActuatorValues last_ = plant::ActuatorValues::Zero();
  std::uint32_t last_mask_ = 0;
  int samples_ = 0;
  double start_s_ = 0.0;
  double end_s_ = 0.0;
};

}  // namespace vtol::scenario
