// Command quality of one phase (see command_quality.hpp).
#include "vtol/scenario/command_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtol::scenario {

const char* group_name(ActuatorGroup group) {
  switch (group) {
    case ActuatorGroup::kRotors: return "rotors";
    case ActuatorGroup::kTilts: return "tilts";
    case ActuatorGroup::kSurfaces: return "surfaces";
  }
  return "";
}

ActuatorGroup group_of(vehicle::ActuatorKind kind) {
  switch (kind) {
    case vehicle::ActuatorKind::kRotorThrust: return ActuatorGroup::kRotors;
    case vehicle::ActuatorKind::kTilt: return ActuatorGroup::kTilts;
    default: return ActuatorGroup::kSurfaces;
  }
}

CommandQualityMeter::CommandQualityMeter(const std::vector<vehicle::ActuatorInfo>& actuators, double limit_tolerance_fraction)
    : actuators_(actuators), limit_tolerance_fraction_(limit_tolerance_fraction), moments_(actuators.size()) {}

void CommandQualityMeter::add(double time_s, const plant::ActuatorValues& command, std::uint32_t judged_mask) {
  if (samples_ == 0) start_s_ = time_s;
  for (std::size_t i = 0; i < actuators_.size(); ++i) {
    if (!(judged_mask >> i & 1u)) continue;
    Moments& m = moments_[i];
    const double u = command[static_cast<int>(i)];
    // A step counts only between two judged samples of the actuator.
    if (samples_ > 0 && (last_mask_ >> i & 1u)) m.total_variation += std::abs(u - last_[static_cast<int>(i)]);
    ++m.count;
    const double delta = u - m.mean;
    m.mean += delta / m.count;
    m.m2 += delta * (u - m.mean);
    const vehicle::ActuatorInfo& a = actuators_[i];
    const double tolerance = limit_tolerance_fraction_ * (a.max - a.min);
    if (u <= a.min + tolerance || u >= a.max - tolerance) ++m.on_limit;
  }
  last_ = command;
  last_mask_ = judged_mask;
  end_s_ = time_s;
  ++samples_;
}

PhaseQuality CommandQualityMeter::result() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PhaseQuality q{samples_ > 0 ? start_s_ : nan, samples_ > 0 ? end_s_ : nan, {}};
  const double duration_s = end_s_ - start_s_;
  for (int g = 0; g < kActuatorGroupCount; ++g) {
    double tv = 0.0, spread = 0.0, on_limit = 0.0;
    bool any = false;
    for (std::size_t i = 0; i < actuators_.size(); ++i) {
      const Moments& m = moments_[i];
      if (static_cast<int>(group_of(actuators_[i].kind)) != g || m.count == 0) continue;
      any = true;
      tv += m.total_variation;
      spread = std::max(spread, std::sqrt(m.m2 / m.count));
      on_limit = std::max(on_limit, static_cast<double>(m.on_limit) / m.count);
    }
    q.groups[g] = {any && samples_ > 1 && duration_s > 0.0 ? tv / duration_s : nan, any ? spread : nan, any ? on_limit : nan};
  }
  return q;
}

}  // namespace vtol::scenario
