// Where the IDL enums meet the core's (vtol/common/flight_phase.hpp, fault_kind.hpp): every
// edge converts them by cast, so their values must agree, checked here once at compile time.
#include "common.h"
#include "vtol/common/fault_kind.hpp"
#include "vtol/common/flight_phase.hpp"

namespace vtol {

static_assert(static_cast<int>(FlightPhase::kGround) == vtol_msg_PHASE_GROUND);
static_assert(static_cast<int>(FlightPhase::kMultirotor) == vtol_msg_PHASE_MULTIROTOR);
static_assert(static_cast<int>(FlightPhase::kTransitionToFixedWing) == vtol_msg_PHASE_TRANSITION_TO_FW);
static_assert(static_cast<int>(FlightPhase::kFixedWing) == vtol_msg_PHASE_FIXED_WING);
static_assert(static_cast<int>(FlightPhase::kTransitionToMultirotor) == vtol_msg_PHASE_TRANSITION_TO_MC);
static_assert(static_cast<int>(FlightPhase::kLanding) == vtol_msg_PHASE_LANDING);
static_assert(kFlightPhaseCount == vtol_msg_PHASE_LANDING + 1);
static_assert(static_cast<int>(FaultKind::kNone) == vtol_msg_FAULT_NONE);
static_assert(static_cast<int>(FaultKind::kLoss) == vtol_msg_FAULT_LOSS);
static_assert(static_cast<int>(FaultKind::kLock) == vtol_msg_FAULT_LOCK);

}  // namespace vtol
