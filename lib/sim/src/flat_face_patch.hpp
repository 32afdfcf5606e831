#pragma once
// The contact of a peg's flat end face with a flat support (the ring's top annulus, the table), as an
// area patch instead of Bullet's ≤ 4 GJK manifold points.
//
// Why: a flat face on a flat support is statically indeterminate for a rigid solver; Bullet carries it on
// up to four points gathered over steps, so the centre of pressure (and the torque at the wrist) lands
// anywhere on the face. A real peg pressed beyond the clearance is carried by the crescent between its rim
// and the hole's edge, and the centre of pressure lies between the crescent's chord (a soft wrist lets the
// peg tip onto the two points where the rim crosses the hole edge) and its area centroid (a stiff one
// keeps it flat). This module gives the solver that crescent.
//
// Geometry (support frame: the support's surface is z = 0, outward normal +z; the region is the annulus
// r_in ≤ |x_xy| ≤ r_out): the face disc (centre c, in-plane unit axes u, v, radius r) is cut into 16
// angular wedges about its centre (6 when it all lies on the support: fewer solver rows on the table),
// spread over the angles where the face overlaps the region (for a peg centred over the hole: the rim
// arc outside the hole, where the crescent is). Along each wedge's middle
// ray the face meets the region in ≤ 2 intervals [a, b]. Each interval stands for the wedge's area
// A = Δφ (b² − a²)/2 with centroid radius ρ̄ = 2(b³ − a³) / 3(b² − a²), and is carried by two points, at
// a (on the hole-edge arc, or the centre) and at b (on the rim), sharing A so that both the area and its
// first moment are exact: w_b = A (ρ̄ − a)/(b − a), w_a = A − w_b. So a flat, fully pressed face gives
// the centroid, and a tipped one pivots on the crescent's true boundary (its tips are the chord's ends).
// Each point's share of the patch is its weight over the region's total area: the contact law gives it
// that share of the material's spring and damper, so the patch as a whole obeys the same force law as a
// single point contact (tests/sim/contact_model_test.cpp), whatever its size.
// A crescent's touching points (up to 32, each with a normal and two friction rows: 76 % of a landed
// step was the solver) are then replaced by a few of them with the same moments of order 0 to 2 in the
// face plane (moment_reduction.hpp): under a law affine in the gap the patch's wrench and the solved
// impulses depend on nothing else, so the solver gets 8 points (4 mirror pairs) where it had 32; with 100
// iterations the landed centre of pressure of both agrees to 2 µm.
#include <btBulletCollisionCommon.h>

#include <array>

namespace sim::detail {

/// A peg's end face seen from a support frame.
struct FaceInSupport {
  btVector3 centre;  ///< face centre
  btVector3 u, v;    ///< unit in-plane axes of the face
  btVector3 axis;    ///< unit axis of the peg, from the face into the peg
  double radius_m = 0;

  /// The face of a cylinder (axis z, half-height h, radius r) whose body frame is `tool_in_support`.
  static FaceInSupport ofCylinder(const btTransform& tool_in_support, double half_height_m, double radius_m);
  /// Height of the face's lowest point above the support plane.
  double lowestZ() const;
};

/// The support's flat region: an annulus about the support frame's z axis (r_in = 0: a full plane).
struct SupportRegion {
  double inner_radius_m = 0;
  double outer_radius_m = 1e9;
};

constexpr int kPatchRays = 16;     ///< wedges over a crescent (the face partly over the hole)
constexpr int kPatchRaysFull = 6;  ///< wedges over a whole face (on the table): rim hexagon and centre
constexpr int kPatchSlots = 4 * kPatchRays + 1;  ///< 2 intervals x 2 ends per ray, + the face centre

struct PatchPoint {
  btVector3 on_face;   ///< support frame; its z is the signed gap (< 0: penetration)
  double share = 0;    ///< fraction of the patch's area this point carries
  int slot = 0;        ///< stable index (ray, interval, end) for warm starting
};

struct Patch {
  std::array<PatchPoint, kPatchSlots> points;
  int count = 0;
  /// The slots that lead the atoms a crescent's last reduction kept: the next step reuses them while they
  /// still carry its moments with positive weights, so the set (and the solver's rows) changes only when a
  /// weight reaches zero, not when rounding flips a choice of the reduction.
  std::array<int, 6> reduced_slots{};
  int reduced_count = 0;
};

/// The patch of `face` on `region` (all points of the overlap, touching or not; with `reduce_crescent`, a
/// crescent's touching points reduced to their moments, the others dropped). True when the patch
/// regime applies: the face is within `max_tilt_cos` of parallel to the support and no part of it is
/// deeper than `max_depth_m` below the plane; otherwise the caller runs its general narrow phase.
bool facePatch(const FaceInSupport& face, const SupportRegion& region, Patch& out, bool reduce_crescent = false);

/// Thresholds of the patch regime: the face must be within 2° of the support plane and its lowest point
/// above −0.25 mm (a landed peg presses ≤ 0.1 mm in; a peg in the hole is far below).
constexpr double kPatchMaxTiltCos = 0.99939082701909576;  // cos 2°
constexpr double kPatchMaxDepthM = 0.00025;

/// The manifolds that carry a patch: kPatchSlots points over ⌈kPatchSlots / 4⌉ Bullet manifolds between
/// the tool and the support, rebuilt every step; the solver's impulses are carried over per slot (warm
/// starting). Points carry their share in m_userPersistentData (a pointer into this object; Bullet only
/// reads that field through gContactDestroyedCallback, which this library never sets).
class PatchManifolds {
 public:
  PatchManifolds() = default;
  PatchManifolds(const PatchManifolds&) = delete;
  PatchManifolds& operator=(const PatchManifolds&) = delete;

  /// Replaces the points by the touching points (gap ≤ 0) of `patch`. `support_world` is the support
  /// frame in the world; the manifolds' body 0 is `tool`.
  void write(btDispatcher& dispatcher, const btCollisionObject* tool, const btCollisionObject* support,
             const btTransform& support_world, const Patch& patch);
  void clear();
  /// Returns the manifolds to the dispatcher (call before the owner goes).
  void release(btDispatcher& dispatcher);
  void appendTo(btManifoldArray& out) const;

 private:
  static constexpr int kManifolds = (kPatchSlots + 3) / 4;
  struct Warm {
    double normal = 0, lateral1 = 0, lateral2 = 0;
    bool valid = false;
  };
  std::array<btPersistentManifold*, kManifolds> manifolds_{};
  std::array<double, kPatchSlots> shares_{};
  std::array<Warm, kPatchSlots> warm_{};
};

/// The share a contact point carries (1 for a point that is not part of a patch).
inline double contactShare(const btManifoldPoint& point) {
  return point.m_userPersistentData ? *static_cast<const double*>(point.m_userPersistentData) : 1.0;
}

}  // namespace sim::detail
