// Where the tilt of an idle rotor points: at the direction in which its thrust would cut the
// wrench the last step could not meet.
//
// The linearised problem sees a rotor's tilt only through T0 g'(t0), its thrust at the
// linearisation point times the tilt derivative of its direction, so the tilt of a rotor at
// zero thrust has no column: only its trim moves it. If the rotor's direction at that tilt
// makes its thrust harmful (a rear rotor scheduled 30 deg forward while the vehicle must
// brake), the thrust stays at zero and the tilt at the trim, step after step: a saddle of the
// bilinear problem, not its optimum (T g(t) with the tilt turned back and thrust on).
//
// With the last step's multipliers lambda = W s (W = gamma diag(p), s the normalised wrench
// error), raising an idle rotor's thrust at tilt t lowers the slack cost at the rate
// 2 lambda' Bn(t), where Bn(t) = S^-1 (sin t g_x + cos t g_z), the normalised wrench of one
// newton along the rotor's direction at t. The aim is the tilt within the servo's limits that
// maximises it; where it is positive, the rotor's tilt trim is the aim instead of the schedule,
// so the tilt turns there at its rate limit and the next steps find the thrust useful. Only
// after a saturated step (a met wrench leaves lambda of the order of the trim costs, not a
// direction worth turning for), in the phases the config names (weak_actuators.idle_tilt_aim).
#pragma once

#include "vtol/allocation/allocation_config.hpp"
#include "vtol/allocation/allocation_problem.hpp"
#include "vtol/allocation/allocation_types.hpp"
#include "vtol/allocation/tilt_trim_override.hpp"
#include "vtol/vehicle/effectiveness.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::allocation {

// The aims for the next step from a solved step: its problem and normalised solution x.
TiltTrimOverride aim_idle_tilts(const vehicle::VehicleDescription& vehicle, const vehicle::EffectivenessModel& model,
                                const AllocationConfig& config, FlightPhase phase, const AllocationProblem& solved,
                                const ActuatorVector& x);

}  // namespace vtol::allocation
