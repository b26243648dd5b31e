// Builds the plant's DART world: an airframe body on a free joint, one body per tilting arm
// on a revolute joint (axis -y body, so the joint angle is the tilt and the arm's -z is the
// thrust direction (sin t, 0, -cos t)), contact spheres at the gear points, the airframe's
// crash boxes, and a static ground whose top face is the NED plane z = 0.
//
// Mass split: each arm carries arm_mass at its hub (centre of mass on the tilt axis, so a
// tilt does not move the centre of gravity), the airframe the rest, placed and shaped so
// the assembly has the description's mass, centre of gravity (body origin) and inertia.
// Private to sim/: the only place that includes DART headers besides the plant.
#pragma once

#include <dart/collision/CollisionResult.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/ShapeFrame.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/simulation/World.hpp>
#include <vector>

#include "vtol/sim/plant_config.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::sim::detail {

struct DartAirframe {
  dart::simulation::WorldPtr world;
  dart::dynamics::SkeletonPtr vehicle;
  dart::dynamics::SkeletonPtr ground;
  dart::dynamics::FreeJoint* root = nullptr;
  dart::dynamics::BodyNode* airframe = nullptr;
  std::vector<dart::dynamics::BodyNode*> arms;
  std::vector<dart::dynamics::RevoluteJoint*> tilt_joints;
  std::vector<const dart::dynamics::ShapeFrame*> crash_shapes;  // airframe boxes
};

DartAirframe build_dart_airframe(const vehicle::VehicleDescription& vehicle, const PlantConfig& config);

// Inertia of the airframe body about its own centre of mass once the arms' share is taken
// out; a ConfigError when what is left is not a physical inertia.
struct AirframeMassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d centre_of_mass_body_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();
};
AirframeMassProperties airframe_mass_properties(const vehicle::VehicleDescription& vehicle, const PlantConfig& config);

// True when a contact involves one of the shapes in `shapes`.
bool contact_touches(const dart::collision::Contact& contact, const std::vector<const dart::dynamics::ShapeFrame*>& shapes);

}  // namespace vtol::sim::detail
