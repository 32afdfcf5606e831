#include "shapes.hpp"

#include <LinearMath/btConvexHullComputer.h>

#include <cmath>
#include <vector>

#include "bullet_convert.hpp"

namespace sim::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

// An annular sector between angles a0 and a1: a flat inner face whose corners lie at r_in, outer
// corners on r_out, optional 45° chamfer. The hole is a polygon whose flats (at r_in cos(half)) and
// corners (at r_in) straddle the nominal radius r by the same amount, r_in (1 + cos(half)) / 2 = r:
// flats on the circle would leave the corners the whole polygon error further out, and the landing
// at 1.2 mm offset towards a corner would rest on a sliver narrower than the collision margins.
std::vector<double> sectorPoints(const RingSpec& ring, double a0, double a1) {
  const double half = 0.5 * (a1 - a0);
  const double r_in = ring.inner_diameter_m / (1.0 + std::cos(half));
  const double r_out = 0.5 * ring.outer_diameter_m;
  const double c = ring.chamfer_m / std::cos(half);
  std::vector<double> pts;
  auto add = [&pts](double r, double a, double z) {
    pts.push_back(r * std::cos(a));
    pts.push_back(r * std::sin(a));
    pts.push_back(z);
  };
  for (const double a : {a0, a1}) {
    add(r_out, a, 0.0);
    add(r_out, a, -ring.height_m);
    add(r_in, a, -ring.height_m);
    add(r_in, a, -ring.chamfer_m);
    if (ring.chamfer_m > 0) add(r_in + c, a, 0.0);
  }
  return pts;
}

// The hull of every sector, shrunk by the margin, for one ring geometry. A batch builds a fresh world for
// every trial from the same ring, and the hulls (btConvexHullComputer, the larger part of a world's build)
// come out the same each time; this keeps the last geometry's, per thread.
struct SectorHulls {
  double inner_diameter_m = -1, outer_diameter_m = -1, height_m = -1, chamfer_m = -1, margin_m = -1;
  int pieces = -1;
  std::vector<std::vector<btVector3>> vertices;

  bool matches(const RingSpec& ring, double margin) const {
    return ring.inner_diameter_m == inner_diameter_m && ring.outer_diameter_m == outer_diameter_m &&
           ring.height_m == height_m && ring.chamfer_m == chamfer_m && ring.pieces == pieces && margin == margin_m;
  }
};

const SectorHulls& sectorHulls(const RingSpec& ring, double margin_m) {
  thread_local SectorHulls cache;
  if (cache.matches(ring, margin_m)) return cache;
  cache = SectorHulls{ring.inner_diameter_m, ring.outer_diameter_m, ring.height_m, ring.chamfer_m, margin_m,
                      ring.pieces, {}};
  const double sector = 2.0 * kPi / ring.pieces;
  for (int i = 0; i < ring.pieces; ++i) {
    const auto pts = sectorPoints(ring, i * sector, (i + 1) * sector);
    btConvexHullComputer hull;
    hull.compute(pts.data(), 3 * static_cast<int>(sizeof(double)), static_cast<int>(pts.size() / 3), margin_m, 0);
    cache.vertices.emplace_back(&hull.vertices[0], &hull.vertices[0] + hull.vertices.size());
  }
  return cache;
}

}  // namespace

btBoxShape* makeBox(const Eigen::Vector3d& size_m, double margin_m, ShapeStore& store) {
  // btBoxShape keeps its outer extents when the margin changes (the core shrinks instead).
  auto* box = store.make<btBoxShape>(toBt(Eigen::Vector3d(0.5 * size_m)));
  box->setMargin(margin_m);
  return box;
}

RingShape makeRingShape(const RingSpec& ring, double margin_m, ShapeStore& store) {
  auto* staging = store.make<btCompoundShape>(true, ring.pieces + ring.feet);
  std::vector<btScalar> masses;
  const SectorHulls& hulls = sectorHulls(ring, margin_m);
  for (int i = 0; i < ring.pieces; ++i) {
    auto* piece = store.make<btConvexHullShape>();
    for (const btVector3& v : hulls.vertices[static_cast<std::size_t>(i)]) piece->addPoint(v, false);
    // Margin first: the cached bounding box includes it, and Bullet's default (4 cm) would make every
    // piece's box overlap the table and the peg.
    piece->setMargin(margin_m);
    piece->recalcLocalAabb();
    staging->addChildShape(btTransform::getIdentity(), piece);
    masses.push_back(1.0);
  }
  // Feet: the table contact goes through a few pads instead of every sector, which keeps the
  // ring–table manifolds (and solver rows) few; the sectors float foot_height_m above the table.
  const double r_mid = 0.25 * (ring.inner_diameter_m + ring.outer_diameter_m);
  const double wall = 0.5 * (ring.outer_diameter_m - ring.inner_diameter_m);
  const double foot_width = std::min(0.8 * wall, 2.0 * r_mid * std::sin(kPi / ring.feet));
  auto* foot = makeBox({0.8 * wall, foot_width, ring.foot_height_m}, margin_m, store);
  for (int j = 0; j < ring.feet; ++j) {
    const double a = (j + 0.5) * 2.0 * kPi / ring.feet;
    btTransform t(btQuaternion(btVector3(0, 0, 1), a),
                  btVector3(r_mid * std::cos(a), r_mid * std::sin(a), -ring.height_m - 0.5 * ring.foot_height_m));
    staging->addChildShape(t, foot);
    masses.push_back(0.1);
  }
  // Bullet wants the body frame at the centre of mass on principal axes: shift the children.
  btScalar total = 0;
  for (auto m : masses) total += m;
  for (auto& m : masses) m *= ring.mass_kg / total;
  RingShape out;
  btVector3 principal_inertia;
  btTransform principal;
  staging->calculatePrincipalAxisTransform(masses.data(), principal, principal_inertia);
  // With N-fold symmetry (N ≥ 3) the ring-frame axes are already principal, but the eigen solver may
  // return any rotation about z; keep the ring's axes, so that the peg's bounding box in the
  // compound's frame (which picks the children to test) is not inflated by that rotation.
  const btMatrix3x3& r = principal.getBasis();
  const btMatrix3x3 tensor = r.scaled(principal_inertia) * r.transpose();
  const btVector3 inertia(tensor[0][0], tensor[1][1], tensor[2][2]);
  principal.setBasis(btMatrix3x3::getIdentity());
  out.shape = store.make<btCompoundShape>(true, ring.pieces + ring.feet);
  for (int i = 0; i < staging->getNumChildShapes(); ++i)
    out.shape->addChildShape(principal.inverse() * staging->getChildTransform(i), staging->getChildShape(i));
  out.shape->setMargin(margin_m);
  out.ring_to_body = principal;
  out.inertia = inertia;
  return out;
}

}  // namespace sim::detail
