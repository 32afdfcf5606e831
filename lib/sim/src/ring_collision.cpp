#include "ring_collision.hpp"

#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btCompoundCollisionAlgorithm.h>

#include <algorithm>
#include <cmath>

#include "crowned_cylinder_shape.hpp"

namespace sim::detail {
namespace {

double cross2(const btVector3& o, const btVector3& a, const btVector3& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain: the counter-clockwise convex hull of the points' xy.
std::vector<btVector3> hull2d(std::vector<btVector3> p) {
  std::sort(p.begin(), p.end(), [](const btVector3& a, const btVector3& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<btVector3> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

double distanceToSegment2(double px, double py, const btVector3& a, const btVector3& b) {
  const double ex = b.x() - a.x(), ey = b.y() - a.y();
  const double len2 = ex * ex + ey * ey;
  const double t = len2 > 0 ? std::clamp(((px - a.x()) * ex + (py - a.y()) * ey) / len2, 0.0, 1.0) : 0.0;
  const double dx = px - a.x() - t * ex, dy = py - a.y() - t * ey;
  return dx * dx + dy * dy;
}

/// The tool seen from the compound's frame: the cylinder that bounds it (axis a through p, radius r,
/// half-height h; exact for a peg) and, for a crowned peg, the ball of its cap.
struct ToolReach {
  btVector3 centre, axis;
  double radius = 0, half_height = 0;
  bool has_ball = false;
  btVector3 ball_centre;
  double ball_radius = 0;

  /// max over the bounding cylinder of x·dir (dir unit length): p·dir + h |a·dir| + r sqrt(1 − (a·dir)²)
  double support(const btVector3& dir) const {
    const double along = axis.dot(dir);
    return centre.dot(dir) + half_height * std::abs(along) + radius * std::sqrt(std::max(0.0, 1.0 - along * along));
  }
};

bool mayTouch(const ChildPrism& prism, const ToolReach& tool, double tol) {
  if (!prism.bounded) return true;
  if (tool.has_ball) {
    // dist(c, prism)² = (xy distance to the footprint)² + (z distance to the slab)²
    const btVector3& c = tool.ball_centre;
    bool inside = true;
    for (const auto& e : prism.edges) inside = inside && e.mx * c.x() + e.my * c.y() <= e.d;
    double dxy2 = 0;
    if (!inside) {
      dxy2 = 1e300;
      for (std::size_t i = 0; i < prism.corners.size(); ++i)
        dxy2 = std::min(dxy2, distanceToSegment2(c.x(), c.y(), prism.corners[i],
                                                 prism.corners[(i + 1) % prism.corners.size()]));
    }
    const double dz = std::max({0.0, c.z() - prism.z_max, prism.z_min - c.z()});
    const double reach = tool.ball_radius + tol;
    if (dxy2 + dz * dz > reach * reach) return false;
  }
  if (-tool.support(btVector3(0, 0, -1)) > prism.z_max + tol) return false;
  if (tool.support(btVector3(0, 0, 1)) < prism.z_min - tol) return false;
  for (const auto& e : prism.edges)
    if (-tool.support(btVector3(-e.mx, -e.my, 0)) > e.d + tol) return false;
  return true;
}

class RingCollisionAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  RingCollisionAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
                         const btCollisionObjectWrapper* body1, bool tool_first, const std::vector<ChildPrism>& prisms,
                         const RingCollisionOptions& options)
      : btActivatingCollisionAlgorithm(ci, body0, body1), tool_first_(tool_first), prisms_(prisms), options_(options) {
    children_.resize(static_cast<int>(prisms.size()), nullptr);
    const btCollisionShape* tool = (tool_first ? body0 : body1)->getCollisionShape();
    if (const auto* crowned = dynamic_cast<const CrownedCylinderShape*>(tool)) {
      radius_ = crowned->radiusM();
      half_height_ = crowned->halfHeightM();
      has_ball_ = crowned->containedInCapBall();
      ball_local_ = crowned->capCentre();
      ball_radius_ = crowned->capRadiusM();
    } else {
      // registerRingCollision only registers cylinders besides the crowned peg
      const btVector3 half = static_cast<const btCylinderShapeZ*>(tool)->getHalfExtentsWithMargin();
      radius_ = half.x();
      half_height_ = half.z();
      patch_ = std::make_unique<PatchState>();  // once per pair, not per step; kept out of Bullet's algorithm pool
    }
  }
  ~RingCollisionAlgorithm() override {
    for (int i = 0; i < children_.size(); ++i) release(i);
    if (patch_) patch_->manifolds.release(*m_dispatcher);
  }

  void processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                        const btDispatcherInfo& info, btManifoldResult* result) override {
    const btCollisionObjectWrapper* ring = tool_first_ ? body1 : body0;
    const btCollisionObjectWrapper* tool = tool_first_ ? body0 : body1;
    const auto* compound = static_cast<const btCompoundShape*>(ring->getCollisionShape());
    if (patch_) {
      const btTransform top_world = ring->getWorldTransform() * options_.top.in_compound;
      const FaceInSupport face =
          FaceInSupport::ofCylinder(top_world.inverseTimes(tool->getWorldTransform()), half_height_, radius_);
      if (facePatch(face, options_.top.region, patch_->patch, options_.top.reduce_crescent)) {
        for (int i = 0; i < children_.size(); ++i) release(i);
        patch_->manifolds.write(*m_dispatcher, tool->getCollisionObject(), ring->getCollisionObject(), top_world,
                                patch_->patch);
        return;
      }
      patch_->manifolds.clear();
    }
    // As Bullet's compound algorithm: refresh every child manifold, then run the children in reach.
    for (int i = 0; i < children_.size(); ++i) {
      if (!children_[i]) continue;
      manifolds_.resize(0);
      children_[i]->getAllContactManifolds(manifolds_);
      for (int m = 0; m < manifolds_.size(); ++m) {
        if (manifolds_[m]->getNumContacts() == 0) continue;
        result->setPersistentManifold(manifolds_[m]);
        result->refreshContactPoints();
        result->setPersistentManifold(nullptr);
      }
    }
    const btTransform tool_in_ring = ring->getWorldTransform().inverseTimes(tool->getWorldTransform());
    const ToolReach reach{tool_in_ring.getOrigin(), tool_in_ring.getBasis().getColumn(2), radius_, half_height_,
                          has_ball_,           tool_in_ring * ball_local_,          ball_radius_};
    for (int i = 0; i < children_.size(); ++i) {
      if (options_.prune && !mayTouch(prisms_[static_cast<std::size_t>(i)], reach, options_.tolerance_m)) {
        release(i);  // its manifold goes with it: no stale points
        continue;
      }
      const btTransform child_world = ring->getWorldTransform() * compound->getChildTransform(i);
      btCollisionObjectWrapper child(ring, compound->getChildShape(i), ring->getCollisionObject(), child_world, -1, i);
      if (!children_[i])
        children_[i] = m_dispatcher->findAlgorithm(&child, tool, nullptr, BT_CONTACT_POINT_ALGORITHMS);
      const bool ring_is_body0 = result->getBody0Internal() == ring->getCollisionObject();
      const btCollisionObjectWrapper* saved = ring_is_body0 ? result->getBody0Wrap() : result->getBody1Wrap();
      if (ring_is_body0) {
        result->setBody0Wrap(&child);
        result->setShapeIdentifiersA(-1, i);
      } else {
        result->setBody1Wrap(&child);
        result->setShapeIdentifiersB(-1, i);
      }
      children_[i]->processCollision(&child, tool, info, result);
      if (ring_is_body0) result->setBody0Wrap(saved);
      else result->setBody1Wrap(saved);
    }
  }

  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;  // no continuous collision detection in these worlds
  }

  void getAllContactManifolds(btManifoldArray& out) override {
    for (int i = 0; i < children_.size(); ++i)
      if (children_[i]) children_[i]->getAllContactManifolds(out);
    if (patch_) patch_->manifolds.appendTo(out);
  }

 private:
  void release(int i) {
    if (!children_[i]) return;
    children_[i]->~btCollisionAlgorithm();
    m_dispatcher->freeCollisionAlgorithm(children_[i]);
    children_[i] = nullptr;
  }

  struct PatchState {
    Patch patch;
    PatchManifolds manifolds;
  };

  bool tool_first_;
  const std::vector<ChildPrism>& prisms_;
  const RingCollisionOptions& options_;
  std::unique_ptr<PatchState> patch_;  ///< flat peg only
  double radius_ = 0, half_height_ = 0;
  bool has_ball_ = false;
  btVector3 ball_local_{0, 0, 0};
  double ball_radius_ = 0;
  btAlignedObjectArray<btCollisionAlgorithm*> children_;
  btManifoldArray manifolds_;  // reused: no allocation per step
};

}  // namespace

std::vector<ChildPrism> childPrisms(const btCompoundShape& compound) {
  std::vector<ChildPrism> out(static_cast<std::size_t>(compound.getNumChildShapes()));
  for (int i = 0; i < compound.getNumChildShapes(); ++i) {
    const auto* poly = dynamic_cast<const btPolyhedralConvexShape*>(compound.getChildShape(i));
    if (!poly || poly->getNumVertices() < 4) continue;
    const btTransform& t = compound.getChildTransform(i);
    const double margin = poly->getMargin();  // the surface is the vertices' hull inflated by it
    ChildPrism& prism = out[static_cast<std::size_t>(i)];
    std::vector<btVector3> points;
    prism.z_min = 1e300;
    prism.z_max = -1e300;
    for (int v = 0; v < poly->getNumVertices(); ++v) {
      btVector3 p;
      poly->getVertex(v, p);
      p = t * p;
      prism.z_min = std::min(prism.z_min, p.z() - margin);
      prism.z_max = std::max(prism.z_max, p.z() + margin);
      points.emplace_back(p.x(), p.y(), 0);
    }
    const std::vector<btVector3> hull = hull2d(points);
    const std::size_t n = hull.size();
    if (n < 3) continue;
    // The surface is the hull inflated by the margin, which lies inside the hull's faces moved out by
    // it: edges at d + margin, corners where consecutive moved edges meet.
    for (std::size_t k = 0; k < n; ++k) {
      const btVector3& a = hull[k];
      const btVector3& b = hull[(k + 1) % n];
      const double ex = b.x() - a.x(), ey = b.y() - a.y(), len = std::sqrt(ex * ex + ey * ey);
      const double mx = ey / len, my = -ex / len;  // outward for a counter-clockwise polygon
      prism.edges.push_back({mx, my, mx * a.x() + my * a.y() + margin});
    }
    for (std::size_t k = 0; k < n; ++k) {
      const auto& e0 = prism.edges[(k + n - 1) % n];
      const auto& e1 = prism.edges[k];
      const double det = e0.mx * e1.my - e0.my * e1.mx;
      prism.corners.emplace_back((e0.d * e1.my - e0.my * e1.d) / det, (e0.mx * e1.d - e0.d * e1.mx) / det, 0.0);
    }
    prism.bounded = true;
  }
  return out;
}

RingCollisionCreateFunc::RingCollisionCreateFunc(const btCompoundShape* ring, std::vector<ChildPrism> prisms,
                                                 bool tool_first, const RingCollisionOptions& options)
    : ring_(ring), prisms_(std::move(prisms)), tool_first_(tool_first), options_(options) {}

btCollisionAlgorithm* RingCollisionCreateFunc::CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                                       const btCollisionObjectWrapper* body0,
                                                                       const btCollisionObjectWrapper* body1) {
  const btCollisionObjectWrapper* ring = tool_first_ ? body1 : body0;
  if (ring->getCollisionShape() != ring_) {
    void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(btCompoundCollisionAlgorithm));
    return new (mem) btCompoundCollisionAlgorithm(ci, body0, body1, tool_first_);
  }
  void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(RingCollisionAlgorithm));
  return new (mem) RingCollisionAlgorithm(ci, body0, body1, tool_first_, prisms_, options_);
}

std::vector<std::unique_ptr<RingCollisionCreateFunc>> registerRingCollision(btCollisionDispatcher& dispatcher,
                                                                           const btCompoundShape* ring,
                                                                           const RingCollisionOptions& options) {
  std::vector<std::unique_ptr<RingCollisionCreateFunc>> funcs;
  const std::vector<ChildPrism> prisms = childPrisms(*ring);
  for (const int tool_type : {static_cast<int>(CYLINDER_SHAPE_PROXYTYPE), static_cast<int>(CUSTOM_CONVEX_SHAPE_TYPE)}) {
    funcs.push_back(std::make_unique<RingCollisionCreateFunc>(ring, prisms, true, options));
    dispatcher.registerCollisionCreateFunc(tool_type, COMPOUND_SHAPE_PROXYTYPE, funcs.back().get());
    funcs.push_back(std::make_unique<RingCollisionCreateFunc>(ring, prisms, false, options));
    dispatcher.registerCollisionCreateFunc(COMPOUND_SHAPE_PROXYTYPE, tool_type, funcs.back().get());
  }
  return funcs;
}

}  // namespace sim::detail
