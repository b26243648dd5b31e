#include "vtol/common/control_setpoint_message.hpp"

#include <cmath>

#include "vtol/common/euler_range.hpp"
#include "vtol/common/message_arrays.hpp"

namespace vtol {

using detail::get3;
using detail::put3;

std::optional<ControlSetpoint> from_message(const vtol_msg_ControlSetpoint& m) {
  if (m.phase < vtol_msg_PHASE_GROUND || m.phase > vtol_msg_PHASE_LANDING) return std::nullopt;
  ControlSetpoint sp;
  // FlightPhase follows the IDL enumeration's order (idl_enums.cpp).
  sp.phase = static_cast<FlightPhase>(static_cast<int>(m.phase) - static_cast<int>(vtol_msg_PHASE_GROUND));
  sp.position_ned_m = get3(m.position_ned_m);
  sp.velocity_ned_mps = get3(m.velocity_ned_mps);
  sp.euler_rpy_rad = get3(m.euler_rpy_rad);
  sp.body_rate_radps = get3(m.body_rate_radps);
  sp.airspeed_mps = m.airspeed_mps;
  sp.altitude_m = m.altitude_m;
  const bool finite = sp.velocity_ned_mps.allFinite() && sp.euler_rpy_rad.allFinite() && sp.body_rate_radps.allFinite() &&
                      std::isfinite(sp.airspeed_mps);
  if (!finite || !euler_rpy_in_range(sp.euler_rpy_rad)) return std::nullopt;
  return sp;
}

void to_message(const ControlSetpoint& sp, vtol_msg_ControlSetpoint& out) {
  out.phase = static_cast<vtol_msg_FlightPhase>(static_cast<int>(vtol_msg_PHASE_GROUND) + static_cast<int>(sp.phase));
  put3(sp.position_ned_m, out.position_ned_m);
  put3(sp.velocity_ned_mps, out.velocity_ned_mps);
  put3(sp.euler_rpy_rad, out.euler_rpy_rad);
  put3(sp.body_rate_radps, out.body_rate_radps);
  out.airspeed_mps = sp.airspeed_mps;
  out.altitude_m = sp.altitude_m;
}

}  // namespace vtol
