#pragma once
// Narrow phase between the tool and the ring compound that runs GJK only on the ring pieces the tool
// can touch. Bullet's compound algorithm picks children by bounding boxes; a round peg in a round
// hole has a square box in the compound's frame whose corners overlap most pieces (≈ 60 % of 32),
// and GJK on each was ≈ 60 % of a physics step. Here each child is bounded by a right prism (its
// footprint polygon × z range) and skipped when a separating plane proves the tool cannot reach it:
//   * z: the tool's lowest point is above the prism's top (or its highest below the bottom);
//   * each footprint edge with outward normal m and offset d: min over the tool of x·m > d;
//   * a crowned peg lies inside the ball of its cap (centre c, radius R) when R ≥ h + r²/4h: then
//     dist(c, prism) > R also separates — this is the test that drops the pieces beside the one a
//     landed peg rests on, where the cap hovers micrometres above the top face.
// The tool's extreme points come from its support function, so the tests hold for any orientation.
// Only pairs whose true distance exceeds `tolerance_m` are skipped: those carry no solved contact
// (contact processing threshold 0), so the dynamics are those of Bullet's own compound algorithm.
//
// A flat-ended peg (a btCylinderShapeZ) whose face lies on the ring's top (flat_face_patch.hpp: within
// 2° of parallel, no deeper than 0.25 mm) meets the ring through the analytic crescent patch instead of
// GJK on the pieces; below that (in the hole, or tipped) the pieces' GJK takes over.
#include <btBulletCollisionCommon.h>

#include <memory>
#include <vector>

#include "flat_face_patch.hpp"

namespace sim::detail {

/// A compound child bounded by the prism {x : m_e·x_xy ≤ d_e for every edge e, z_min ≤ z ≤ z_max},
/// all in the compound's frame, margins included.
struct ChildPrism {
  struct Edge {
    double mx, my, d;
  };
  std::vector<Edge> edges;
  std::vector<btVector3> corners;  ///< footprint polygon (z = 0), counter-clockwise, margin included
  double z_min = 0, z_max = 0;
  bool bounded = false;  ///< false: not polyhedral, always tested
};

/// Prisms of every child of `compound` (children must be convex; polyhedral ones get a prism).
std::vector<ChildPrism> childPrisms(const btCompoundShape& compound);

/// The ring's flat top as a support for a flat peg face: its frame in the compound's (body) frame
/// (origin at the hole's top centre, z up) and the flat annulus (inside the chamfer, to the outer edge).
struct RingTop {
  btTransform in_compound = btTransform::getIdentity();
  SupportRegion region;
  /// Carry a crescent on the few points with its moments (flat_face_patch.hpp): exact for contact laws
  /// affine in the gap (linear; rigid's stiff spring), not for Hunt–Crossley's depth^n.
  bool reduce_crescent = false;
};

struct RingCollisionOptions {
  double tolerance_m = 1e-5;  ///< skip pieces farther than this
  bool prune = true;          ///< false: test every piece (Bullet's compound algorithm, plus the flat patch)
  RingTop top;
};

/// The create function to register on the dispatcher for (tool type, compound) and the swapped order.
/// Pairs involving a compound other than `ring` fall back to Bullet's compound algorithm.
class RingCollisionCreateFunc : public btCollisionAlgorithmCreateFunc {
 public:
  RingCollisionCreateFunc(const btCompoundShape* ring, std::vector<ChildPrism> prisms, bool tool_first,
                          const RingCollisionOptions& options);
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1) override;

 private:
  const btCompoundShape* ring_;
  std::vector<ChildPrism> prisms_;
  bool tool_first_;
  RingCollisionOptions options_;
};

/// Registers the ring algorithm for every tool shape type that can meet the ring (peg: cylinder or
/// crowned cylinder). The returned functions must outlive the dispatcher's algorithms.
std::vector<std::unique_ptr<RingCollisionCreateFunc>> registerRingCollision(btCollisionDispatcher& dispatcher,
                                                                           const btCompoundShape* ring,
                                                                           const RingCollisionOptions& options);

}  // namespace sim::detail
