// The flight phase, one definition for every component: same order and values as
// FlightPhase of idl/common.idl (checked where the IDL is mapped, components/common/src/idl_enums.cpp).
#pragma once

namespace vtol {

enum class FlightPhase {
  kGround = 0,
  kMultirotor = 1,
  kTransitionToFixedWing = 2,
  kFixedWing = 3,
  kTransitionToMultirotor = 4,
  kLanding = 5,
};
constexpr int kFlightPhaseCount = 6;

}  // namespace vtol
