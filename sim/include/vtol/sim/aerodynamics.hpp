// Airframe aerodynamics of the plant from the local airflow at each lifting plate: angle of
// attack per plate, lift curve with stall, drag polar, control-surface increments, and the
// fuselage's parasitic drag. Damping is not a separate derivative: it comes out of the
// local velocity omega x r at every plate and surface (roll damping from the wing halves,
// pitch and yaw damping from the tail), so nothing is counted twice.
//
// Not modelled: downwash on the tail, rotor slipstream over the wing, ground effect,
// unsteady (dynamic-stall) effects. Pure function of its inputs: no state, no allocation.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "vtol/sim/plant_types.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::sim {

constexpr int kMaxSurfaces = 8;
using SurfaceDeflections = Eigen::Matrix<double, kMaxSurfaces, 1>;

struct LiftDragCoefficients {
  double lift = 0.0;
  double drag = 0.0;
};

// Coefficients of one plate at angle of attack `alpha_rad` (any angle, reverse flow too).
// With alpha_e = alpha - zero_lift_alpha:
//   attached (|alpha_e| <= stall):  C_L = a alpha_e,  C_D = C_D0 + k C_L^2;
//   past stall: the larger of the post-stall line C_L = a stall + a' (|alpha_e| - stall)
//   and the flat plate C_L = sin(2 alpha_e), C_D = max(C_D0 + k C_L^2, 2 sin^2 alpha_e)
//   (Hoerner's flat-plate normal force 2 sin alpha), so hover and vertical descent see a
//   broadside plate rather than a lift line extrapolated past its range.
LiftDragCoefficients plate_coefficients(const vehicle::PlateDescription& plate, double alpha_rad);

// Air data at the centre of gravity from the body's air-relative velocity.
struct AirData {
  double airspeed_mps = 0.0;
  double angle_of_attack_rad = 0.0;  // atan2(w, u)
  double sideslip_rad = 0.0;         // asin(v / V); 0 below 1e-6 m/s
};
AirData air_data(const Eigen::Vector3d& air_velocity_body_mps);

class AerodynamicModel {
 public:
  explicit AerodynamicModel(const vehicle::VehicleDescription& vehicle);

  // Aerodynamic wrench about the centre of gravity. `air_velocity_body_mps` is the
  // velocity of the centre of gravity relative to the air (body), deflections are in the
  // order of the vehicle's surfaces.
  BodyWrench wrench(const Eigen::Vector3d& air_velocity_body_mps, const Eigen::Vector3d& angular_velocity_body_radps,
                    const SurfaceDeflections& deflection_rad) const;

  double air_density_kgpm3() const { return air_density_; }

 private:
  struct Plate {
    vehicle::PlateDescription description;
    Eigen::Vector3d chord_forward_body;  // normal x span: forward along the chord
  };
  struct Surface {
    int plate = 0;                       // index into plates_
    double area_m2 = 0.0;
    Eigen::Vector3d centre_of_pressure_body_m;
    double lift_slope_per_rad = 0.0;
    double sign = 1.0;                   // +1 when positive deflection adds force along the plate normal
  };
  std::vector<Plate> plates_;
  std::vector<Surface> surfaces_;
  double air_density_;
  double fuselage_drag_area_m2_;
};

// Loads of one rotor in body axes: thrust along the arm's axis, the rotor's in-plane drag
// (H-force, -c_h w v_perp as in the reference Gazebo rotor model) and its reaction torque
// -spin_sign Q_c T d (d the thrust direction). The torque is about the rotor hub; the
// moment of the force about the centre of gravity is for the caller to add.
struct RotorLoads {
  Eigen::Vector3d force_body_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_body_nm = Eigen::Vector3d::Zero();
};
RotorLoads rotor_loads(const vehicle::RotorDescription& rotor, double thrust_n, double speed_radps, double tilt_rad,
                       const Eigen::Vector3d& air_velocity_at_rotor_body_mps, double rotor_drag_coefficient);

}  // namespace vtol::sim
