#pragma once
// Collision shapes of the scene, with explicit margins. Bullet's default margin (4 cm) is larger than
// the peg–ring clearance, so every shape here gets ContactSpec::margin_m and is built so that the
// margin-inflated surface is the nominal surface.
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

#include "sim/world_spec.hpp"

namespace sim::detail {

/// Owns every shape of a world; the compound's children live here too.
struct ShapeStore {
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  template <class T, class... Args>
  T* make(Args&&... args) {
    auto shape = std::make_unique<T>(std::forward<Args>(args)...);
    T* raw = shape.get();
    shapes.push_back(std::move(shape));
    return raw;
  }
};

struct RingShape {
  btCompoundShape* shape = nullptr;
  btTransform ring_to_body;  ///< ring frame (top face centre of the hole) -> principal body frame
  btVector3 inertia;         ///< principal inertia for RingSpec::mass_kg
};

/// The ring as `pieces` convex annular sectors (hull shrunk by the margin, so inflation restores it)
/// plus `feet` thin pads under them. Ring frame: origin at the hole's top-face centre, z up.
RingShape makeRingShape(const RingSpec& ring, double margin_m, ShapeStore& store);

btBoxShape* makeBox(const Eigen::Vector3d& size_m, double margin_m, ShapeStore& store);

}  // namespace sim::detail
