#pragma once
// A convex hull of a robot link's collision mesh as a Bullet shape. Private to lib/sim.
#include <btBulletDynamicsCommon.h>

#include "../shapes.hpp"
#include "sim/mesh.hpp"

namespace sim::detail {

/// The hull shrunk by `margin_m` (so the margin-inflated surface is the mesh's), margin set before the
/// bounding box is cached (as every shape of lib/sim).
btConvexHullShape* makeHullShape(const HullVertices& vertices, double margin_m, ShapeStore& shapes);

}  // namespace sim::detail
