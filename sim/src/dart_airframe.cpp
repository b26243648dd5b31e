#include "dart_airframe.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <dart/collision/CollisionObject.hpp>
#include <dart/collision/dart/DARTCollisionDetector.hpp>
#include <dart/constraint/ConstraintSolver.hpp>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/Inertia.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/SphereShape.hpp>
#include <dart/dynamics/WeldJoint.hpp>

#include "vtol/common/errors.hpp"

namespace vtol::sim::detail {

namespace dd = dart::dynamics;

namespace {

// Inertia of a point mass at r about the origin: m (|r|^2 I - r r^T).
Eigen::Matrix3d point_inertia(double mass, const Eigen::Vector3d& r) {
  return mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
}

void set_contact_material(dd::ShapeNode* node, double friction, double restitution) {
  node->getDynamicsAspect()->setFrictionCoeff(friction);
  node->getDynamicsAspect()->setRestitutionCoeff(restitution);
}

}  // namespace

AirframeMassProperties airframe_mass_properties(const vehicle::VehicleDescription& vehicle, const PlantConfig& config) {
  AirframeMassProperties p;
  const double arm_mass = config.arm_mass_kg;
  p.mass_kg = vehicle.mass_kg - arm_mass * vehicle.rotor_count();
  Eigen::Vector3d arm_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d arm_inertia = Eigen::Matrix3d::Zero();
  for (const auto& r : vehicle.rotors) {
    arm_moment += arm_mass * r.position_body_m;
    arm_inertia += point_inertia(arm_mass, r.position_body_m) + config.arm_inertia_kgm2 * Eigen::Matrix3d::Identity();
  }
  // The whole vehicle's centre of gravity is the body origin.
  p.centre_of_mass_body_m = -arm_moment / p.mass_kg;
  p.inertia_kgm2 = vehicle.inertia_kgm2 - arm_inertia - point_inertia(p.mass_kg, p.centre_of_mass_body_m);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(p.inertia_kgm2);
  const Eigen::Vector3d d = eig.eigenvalues();
  if (d.minCoeff() <= 0.0 || d.maxCoeff() > d.sum() - d.maxCoeff()) {
    throw ConfigError(config.source_file, 0, "arms",
                      "the arms' mass and inertia leave no physical inertia for the airframe of '" + vehicle.name + "'");
  }
  return p;
}

DartAirframe build_dart_airframe(const vehicle::VehicleDescription& vehicle, const PlantConfig& config) {
  DartAirframe a;
  a.world = dart::simulation::World::create("tiltrotor_world");
  a.world->setGravity(Eigen::Vector3d(0.0, 0.0, vehicle.gravity_mps2));  // NED: gravity along +z
  a.world->setTimeStep(config.physics_dt_s());
  a.world->getConstraintSolver()->setCollisionDetector(dart::collision::DARTCollisionDetector::create());

  a.vehicle = dd::Skeleton::create(vehicle.name);
  dd::FreeJoint::Properties root_properties;
  root_properties.mName = "airframe_free";
  dd::BodyNode::Properties airframe_properties;
  airframe_properties.mName = "airframe";
  auto root = a.vehicle->createJointAndBodyNodePair<dd::FreeJoint>(nullptr, root_properties, airframe_properties);
  a.root = root.first;
  a.airframe = root.second;
  const AirframeMassProperties mass = airframe_mass_properties(vehicle, config);
  a.airframe->setInertia(dd::Inertia(mass.mass_kg, mass.centre_of_mass_body_m, mass.inertia_kgm2));

  for (const auto& rotor : vehicle.rotors) {
    dd::RevoluteJoint::Properties joint;
    joint.mName = "tilt_" + rotor.name;
    joint.mAxis = -Eigen::Vector3d::UnitY();
    joint.mT_ParentBodyToJoint = Eigen::Isometry3d::Identity();
    joint.mT_ParentBodyToJoint.translation() = rotor.position_body_m;
    dd::BodyNode::Properties arm_properties;
    arm_properties.mName = "arm_" + rotor.name;
    auto arm = a.vehicle->createJointAndBodyNodePair<dd::RevoluteJoint>(a.airframe, joint, arm_properties);
    // Velocity-driven: the servo model decides the angle, DART the reaction on the airframe.
    arm.first->setActuatorType(dd::Joint::VELOCITY);
    arm.second->setInertia(dd::Inertia(config.arm_mass_kg, Eigen::Vector3d::Zero(),
                                       config.arm_inertia_kgm2 * Eigen::Matrix3d::Identity()));
    a.tilt_joints.push_back(arm.first);
    a.arms.push_back(arm.second);
  }

  // Gear: spheres whose lowest point (body +z) is the gear point.
  for (const auto& gear : vehicle.ground.gear_points_body_m) {
    auto* node = a.airframe->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(
        std::make_shared<dd::SphereShape>(config.gear_radius_m));
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    tf.translation() = gear - Eigen::Vector3d(0.0, 0.0, config.gear_radius_m);
    node->setRelativeTransform(tf);
    set_contact_material(node, config.friction_coefficient, config.restitution);
  }
  for (const auto& box : config.airframe_boxes) {
    auto* node = a.airframe->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(std::make_shared<dd::BoxShape>(box.size_m));
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    tf.translation() = box.centre_body_m;
    node->setRelativeTransform(tf);
    set_contact_material(node, config.friction_coefficient, config.restitution);
    a.crash_shapes.push_back(node);
  }
  a.world->addSkeleton(a.vehicle);

  // Ground: a thick static box below z = 0; restitution 1 so the vehicle's value governs
  // (DART multiplies the two), friction equal to the vehicle's (DART takes the smaller).
  a.ground = dd::Skeleton::create("ground");
  auto ground = a.ground->createJointAndBodyNodePair<dd::WeldJoint>();
  constexpr double kGroundThickness_m = 10.0;
  constexpr double kGroundSide_m = 10000.0;
  auto* ground_node = ground.second->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(
      std::make_shared<dd::BoxShape>(Eigen::Vector3d(kGroundSide_m, kGroundSide_m, kGroundThickness_m)));
  Eigen::Isometry3d ground_tf = Eigen::Isometry3d::Identity();
  ground_tf.translation() = Eigen::Vector3d(0.0, 0.0, 0.5 * kGroundThickness_m);
  ground_node->setRelativeTransform(ground_tf);
  set_contact_material(ground_node, config.friction_coefficient, 1.0);
  a.ground->setMobile(false);
  a.world->addSkeleton(a.ground);
  return a;
}

bool contact_touches(const dart::collision::Contact& contact, const std::vector<const dd::ShapeFrame*>& shapes) {
  const dd::ShapeFrame* first = contact.collisionObject1->getShapeFrame();
  const dd::ShapeFrame* second = contact.collisionObject2->getShapeFrame();
  return std::find(shapes.begin(), shapes.end(), first) != shapes.end() ||
         std::find(shapes.begin(), shapes.end(), second) != shapes.end();
}

}  // namespace vtol::sim::detail
