// Building the Bullet scene of a World from its spec.
#include <algorithm>

#include "bullet_convert.hpp"
#include "crowned_cylinder_shape.hpp"
#include "robot/arm.hpp"
#include "world_impl.hpp"

namespace sim {
namespace {

// Independent random streams per purpose, so that adding a noise source never moves the scene.
constexpr std::uint64_t kSceneStream = 0, kSensorStream = 1, kCameraStream = 2;

std::vector<MaterialSpec> materialTable(const WorldSpec& spec, std::vector<std::string>& names) {
  std::vector<MaterialSpec> table;
  for (const auto& [name, material] : spec.materials) {
    names.push_back(name);
    table.push_back(material);
  }
  return table;
}

}  // namespace

World::Impl::Impl(const WorldSpec& spec_in, std::uint64_t seed_in)
    : spec(spec_in), seed(seed_in), sensor(spec_in.sensor, common::mixSeed(seed_in, kSensorStream)) {
  build();
  if (spec.camera) {
    camera.emplace(*spec.camera, common::mixSeed(seed_in, kCameraStream));
    camera->offer(*world, 0.0);  // frame 0 shows the scene as built
  }
}

World::Impl::~Impl() {
  if (world) {
    if (arm) arm->removeFromWorld();
    if (sensor_joint) world->removeConstraint(sensor_joint.get());
    for (auto& body : bodies) world->removeRigidBody(body.get());
  }
}

btRigidBody* World::Impl::addBody(btCollisionShape* shape, double mass_kg, const btTransform& pose,
                                  const std::string& material, const btVector3* inertia) {
  btVector3 local_inertia(0, 0, 0);
  if (inertia) {
    local_inertia = *inertia;
  } else if (mass_kg > 0) {
    shape->calculateLocalInertia(mass_kg, local_inertia);
  }
  btRigidBody::btRigidBodyConstructionInfo info(mass_kg, nullptr, shape, local_inertia);
  info.m_startWorldTransform = pose;
  auto body = std::make_unique<btRigidBody>(info);
  const auto it = std::find(material_names.begin(), material_names.end(), material);
  body->setUserIndex(static_cast<int>(it - material_names.begin()));
  const auto& m = spec.materials.at(material);
  body->setFriction(m.friction);
  body->setRestitution(m.restitution);
  // Only touching points go to the solver; speculative ones (gap > 0) would only add rows.
  body->setContactProcessingThreshold(0.0);
  btRigidBody* raw = body.get();
  world->addRigidBody(raw);
  bodies.push_back(std::move(body));
  return raw;
}

void World::Impl::build() {
  // Bullet's default pools hold 4096 manifolds and 4096 algorithms (~5 MB written at every build); a scene
  // here has a few dozen. Past the pool Bullet allocates each one on the heap, so the size changes no result.
  btDefaultCollisionConstructionInfo pools;
  pools.m_defaultMaxPersistentManifoldPoolSize = 256;
  pools.m_defaultMaxCollisionAlgorithmPoolSize = 256;
  config = std::make_unique<btDefaultCollisionConfiguration>(pools);
  dispatcher = std::make_unique<btCollisionDispatcher>(config.get());
  broadphase = std::make_unique<btDbvtBroadphase>();
  solver = std::make_unique<detail::ContactLawSolver>(spec.contact, materialTable(spec, material_names));
  if (spec.robot) {
    const std::string& material = spec.robot->material.empty() ? spec.tool.material : spec.robot->material;
    const auto index = std::find(material_names.begin(), material_names.end(), material) - material_names.begin();
    arm = std::make_unique<detail::Arm>(spec, *solver, static_cast<int>(index), shapes);
    world = arm->makeWorld(dispatcher.get(), broadphase.get(), config.get());
  } else {
    world = std::make_unique<btDiscreteDynamicsWorld>(dispatcher.get(), broadphase.get(), solver.get(), config.get());
  }
  world->setGravity(detail::toBt(spec.gravity_m_per_s2));
  auto& info = world->getSolverInfo();
  info.m_numIterations = spec.solver.iterations;
  info.m_erp = spec.solver.erp;
  info.m_erp2 = spec.solver.erp;
  info.m_globalCfm = spec.solver.cfm;
  // A compliant contact's spring acts through its position error; split impulse would move that
  // error out of the velocity solve and make the contact rigid again.
  info.m_splitImpulse = spec.contact.model == ContactModel::rigid && spec.solver.split_impulse;
  info.m_solverMode &= ~SOLVER_RANDMIZE_ORDER;
  // With one friction direction Bullet leaves the perpendicular in-plane direction frictionless
  // when the contact is at rest, and a pushed tool creeps sideways: use both.
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;

  const double margin = spec.contact.margin_m;
  const auto& t = spec.table;
  auto* table_shape = detail::makeBox(t.size_m, margin, shapes);
  const Eigen::Vector3d table_centre(t.center_m.x(), t.center_m.y(), t.top_z_m - 0.5 * t.size_m.z());
  table = addBody(table_shape, 0.0, btTransform(btQuaternion::getIdentity(), detail::toBt(table_centre)),
                  t.material);

  common::Random scene_rng(common::mixSeed(seed, kSceneStream));
  if (spec.ring) buildRing(scene_rng);
  if (spec.parts) buildParts(scene_rng);
  if (arm) {
    buildArmAndTool();
  } else {
    buildFlangeAndTool();
  }
}

void World::Impl::buildRing(common::Random& rng) {
  const RingSpec& r = *spec.ring;
  const auto ring_shape = detail::makeRingShape(r, spec.contact.margin_m, shapes);
  Eigen::Isometry3d pose = nominalRingPose(spec);
  if (r.position_jitter_m > 0) {
    const double dx = rng.uniform(-r.position_jitter_m, r.position_jitter_m);
    const double dy = rng.uniform(-r.position_jitter_m, r.position_jitter_m);
    pose.translation() += Eigen::Vector3d(dx, dy, 0);
  }
  ring_to_body = ring_shape.ring_to_body;
  detail::RingCollisionOptions options;
  options.tolerance_m = 1e-5;  // pairs farther apart than that carry only speculative points, which are not solved
  options.prune = spec.contact.prune_ring_pieces;
  options.top.in_compound = ring_to_body.inverse();
  options.top.region = {0.5 * r.inner_diameter_m + r.chamfer_m, 0.5 * r.outer_diameter_m};
  // A spec built in code keeps the struct's default; Hunt-Crossley never reduces (world_spec.hpp).
  options.top.reduce_crescent = spec.contact.reduce_crescent && spec.contact.model != ContactModel::hunt_crossley;
  ring_collision = detail::registerRingCollision(*dispatcher, ring_shape.shape, options);
  // Mass 0 makes Bullet's body static; it must then get no inertia either (Bullet would invert it).
  ring = r.clamped ? addBody(ring_shape.shape, 0.0, detail::toBt(pose) * ring_to_body, r.material)
                   : addBody(ring_shape.shape, r.mass_kg, detail::toBt(pose) * ring_to_body, r.material,
                             &ring_shape.inertia);
}

void World::Impl::buildParts(common::Random& rng) {
  const PartsSpec& p = *spec.parts;
  auto* shape = detail::makeBox(p.size_m, spec.contact.margin_m, shapes);
  const double clearance = p.size_m.head<2>().norm();  // no overlap whatever the yaws
  std::vector<Eigen::Vector2d> placed;
  for (int i = 0; i < p.count; ++i) {
    Eigen::Vector2d xy;
    bool free = false;
    // Rejection sampling with a bounded number of draws; a crowded region stacks the last parts.
    for (int attempt = 0; attempt < 100 && !free; ++attempt) {
      xy << rng.uniform(p.region_min_m.x(), p.region_max_m.x()), rng.uniform(p.region_min_m.y(), p.region_max_m.y());
      free = std::none_of(placed.begin(), placed.end(),
                          [&](const Eigen::Vector2d& q) { return (q - xy).norm() < clearance; });
    }
    int below = 0;
    for (const auto& q : placed) below += (q - xy).norm() < clearance ? 1 : 0;
    // A uniform yaw without libm: (cos, sin) of the half angle from the unit circle, whose double cover
    // of the rotations makes the yaw uniform too.
    const Eigen::Vector2d half = rng.unitCircle();
    const btTransform pose(btQuaternion(0, 0, half.y(), half.x()),
                           btVector3(xy.x(), xy.y(), spec.table.top_z_m + (below + 0.5) * p.size_m.z()));
    placed.push_back(xy);
    parts.push_back(addBody(shape, p.mass_kg, pose, p.material));
  }
}

btCollisionShape* World::Impl::makeToolShape(double& tool_height_m) {
  const ToolSpec& tool_spec = spec.tool;
  const double margin = spec.contact.margin_m;
  btCollisionShape* tool_shape = nullptr;
  if (tool_spec.type == ToolShape::cylinder) {
    const double radius = 0.5 * tool_spec.diameter_m;
    if (tool_spec.end_crown_radius_m > 0) {
      tool_shape = shapes.make<detail::CrownedCylinderShape>(radius, 0.5 * tool_spec.length_m,
                                                             tool_spec.end_crown_radius_m, margin);
    } else {
      auto* cylinder = shapes.make<btCylinderShapeZ>(btVector3(radius, radius, 0.5 * tool_spec.length_m));
      cylinder->setMargin(margin);  // the cylinder keeps its outer size; its core shrinks
      tool_shape = cylinder;
      face_on_box = detail::registerFaceOnBox(*dispatcher, *config, cylinder);
    }
    tool_height_m = tool_spec.length_m;
  } else if (tool_spec.type == ToolShape::sphere) {
    // A sphere's margin is its radius: its surface is exact without setting one.
    tool_shape = shapes.make<btSphereShape>(0.5 * tool_spec.diameter_m);
    tool_height_m = tool_spec.diameter_m;
  } else {
    tool_shape = detail::makeBox(tool_spec.size_m, margin, shapes);
    tool_height_m = tool_spec.size_m.z();
  }
  return tool_shape;
}

void World::Impl::buildArmAndTool() {
  double tool_height = 0;
  btCollisionShape* tool_shape = makeToolShape(tool_height);
  flange_frame_in_tool = btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 0.5 * tool_height));
  flange_to_tip = detail::translation(0, 0, -tool_height);
  const btTransform flange_frame(btQuaternion::getIdentity(), detail::toBt(spec.flange.start_position_m));
  tool = addBody(tool_shape, spec.tool.mass_kg, flange_frame * flange_frame_in_tool.inverse(), spec.tool.material);
  tool->setActivationState(DISABLE_DEACTIVATION);
  arm->attachTool(tool, flange_frame_in_tool);
  target = detail::toEigen(flange_frame);
  if (!arm->reset(target))
    throw common::InputError({spec.source, 0, 0, "flange.start_position_m"},
                             "the arm cannot reach the start pose (tool pointing down) within its joint limits");
}

void World::Impl::buildFlangeAndTool() {
  const FlangeSpec& f = spec.flange;
  const ToolSpec& tool_spec = spec.tool;
  const double margin = spec.contact.margin_m;
  auto* flange_shape = detail::makeBox(f.size_m, margin, shapes);
  flange_frame_in_body = btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -0.5 * f.size_m.z()));
  const btTransform flange_frame(btQuaternion::getIdentity(), detail::toBt(f.start_position_m));
  flange = addBody(flange_shape, f.mass_kg, flange_frame * flange_frame_in_body.inverse(), tool_spec.material);

  double tool_height = 0;
  btCollisionShape* tool_shape = makeToolShape(tool_height);
  flange_frame_in_tool = btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 0.5 * tool_height));
  flange_to_tip = detail::translation(0, 0, -tool_height);
  tool = addBody(tool_shape, tool_spec.mass_kg, flange_frame * flange_frame_in_tool.inverse(), tool_spec.material);

  for (btRigidBody* b : {flange, tool}) b->setActivationState(DISABLE_DEACTIVATION);
  auto joint = std::make_unique<btFixedConstraint>(*flange, *tool, flange_frame_in_body, flange_frame_in_tool);
  joint->setJointFeedback(&feedback);
  joint->enableFeedback(true);
  world->addConstraint(joint.get(), true);
  sensor_joint = std::move(joint);
  target = detail::toEigen(flange_frame);
}

}  // namespace sim
