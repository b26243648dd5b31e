// Names of the controller's enumerations, for logs and reports (see controller_io.hpp).
#include "vtol/control/controller_io.hpp"

namespace vtol::control {

const char* to_string(FlightPhase phase) {
  switch (phase) {
    case FlightPhase::kGround: return "ground";
    case FlightPhase::kMultirotor: return "multirotor";
    case FlightPhase::kTransitionToFixedWing: return "transition_to_fw";
    case FlightPhase::kFixedWing: return "fixed_wing";
    case FlightPhase::kTransitionToMultirotor: return "transition_to_mc";
    case FlightPhase::kLanding: return "landing";
  }
  return "unknown";
}

}  // namespace vtol::control
