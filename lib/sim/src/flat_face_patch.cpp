#include "flat_face_patch.hpp"

#include <algorithm>
#include <cmath>

#include "moment_reduction.hpp"

namespace sim::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Interval {
  double a, b;
};

/// Roots ρ₁ ≤ ρ₂ of |c + ρ e|² = R² (xy parts; A = |e|², B = c·e, C = |c|²); false if the ray misses.
bool circleRoots(double A, double B, double C, double R, double& r1, double& r2) {
  const double disc = B * B - A * (C - R * R);
  if (disc <= 0) return false;
  const double s = std::sqrt(disc);
  r1 = (-B - s) / A;
  r2 = (-B + s) / A;
  return true;
}

/// The angles (face frame) whose rays can meet the region: for a face centred over the hole, the rim
/// arc outside it (the crescent, |φ − ψ| < θ with cos θ = (r_in² − r² − d²) / 2dr); else all of them.
/// Returns false when the face lies entirely over the hole.
bool angularRange(const FaceInSupport& face, const SupportRegion& region, double& start, double& span) {
  start = 0;
  span = 2 * kPi;
  const double d = std::hypot(face.centre.x(), face.centre.y());
  const double r = face.radius_m, ri = region.inner_radius_m;
  if (ri <= 0 || d >= ri) return true;
  if (d + r <= ri) return false;
  if (r >= ri + d) return true;
  const double cos_theta = std::clamp((ri * ri - r * r - d * d) / (2 * d * r), -1.0, 1.0);
  const double theta = std::acos(cos_theta);
  const btVector3 dir(face.centre.x() / d, face.centre.y() / d, 0);
  const double psi = std::atan2(dir.dot(face.v), dir.dot(face.u));
  start = psi - theta;
  span = 2 * theta;
  return true;
}

/// A point's position in the face's (u, v) frame over the face radius.
struct InFace {
  double x = 0, y = 0;
};

/// The kept atoms, in atoms[0, result): last step's selection when its atoms are all still there and carry
/// the new moments with positive weights (moment_reduction.hpp), else a fresh reduction, remembered.
int reuseOrReduce(Patch& patch, std::array<MomentAtom, kPatchSlots>& atoms, int n, int previous_count) {
  const int k = previous_count;
  if (k > 0) {
    std::array<MomentAtom, kMomentCount> chosen;
    int found = 0;
    for (int c = 0; c < k; ++c)
      for (int a = 0; a < n; ++a)
        if (patch.points[static_cast<std::size_t>(atoms[static_cast<std::size_t>(a)].index)].slot ==
            patch.reduced_slots[static_cast<std::size_t>(c)]) {
          chosen[static_cast<std::size_t>(found++)] = atoms[static_cast<std::size_t>(a)];
          break;
        }
    double target[kMomentCount] = {};
    for (int a = 0; a < n; ++a)
      for (int m = 0; m < kMomentCount; ++m)
        target[m] += atoms[static_cast<std::size_t>(a)].weight * atoms[static_cast<std::size_t>(a)].moments[m];
    if (found == k && weightsForMoments(chosen.data(), k, target)) {
      std::copy(chosen.begin(), chosen.begin() + k, atoms.begin());
      patch.reduced_count = k;  // the same slots
      return k;
    }
  }
  n = reduceToSecondMoments(atoms.data(), n);
  patch.reduced_count = n;
  for (int a = 0; a < n; ++a)
    patch.reduced_slots[static_cast<std::size_t>(a)] =
        patch.points[static_cast<std::size_t>(atoms[static_cast<std::size_t>(a)].index)].slot;
  return n;
}

/// Replaces a crescent's points by a few of its touching ones (gap ≤ 0) with the same moments of order 0
/// to 2 in the face's plane (moment_reduction.hpp): the wrench of the touching points, which alone the
/// solver would use, on about a quarter of the rows. Which points touch is decided on the full set, so a
/// tipped face still pivots on the crescent's tips. Ray j and ray rays−1−j are mirror images about the
/// crescent's axis; each touching pair enters as one atom, so a symmetric crescent keeps a symmetric set
/// (8 points): the solver's partly converged iterates then keep the centre of pressure on the axis, as
/// the full set's do, where an asymmetric 6-point set pushed it (and a free ring's rocking) sideways.
void reduceCrescent(Patch& patch, const std::array<InFace, kPatchSlots>& in_face, int rays, int previous_count) {
  std::array<int, kPatchSlots> at_slot;
  at_slot.fill(-1);
  for (int i = 0; i < patch.count; ++i) {
    const PatchPoint& p = patch.points[static_cast<std::size_t>(i)];
    if (p.on_face.z() <= 0) at_slot[static_cast<std::size_t>(p.slot)] = i;
  }
  std::array<MomentAtom, kPatchSlots> atoms;
  std::array<int, kPatchSlots> partner;  // per point index: its mirror in the same atom, or −1
  int n = 0;
  for (int i = 0; i < patch.count; ++i) {
    const PatchPoint& p = patch.points[static_cast<std::size_t>(i)];
    if (p.on_face.z() > 0) continue;
    const int ray = p.slot / 4;
    const int mirror_slot = p.slot == kPatchSlots - 1 ? p.slot : 4 * (rays - 1 - ray) + p.slot % 4;
    const int m = at_slot[static_cast<std::size_t>(mirror_slot)];
    if (m >= 0 && m < i) continue;  // already in its mirror's atom
    MomentAtom& atom = atoms[static_cast<std::size_t>(n++)];
    const InFace& f = in_face[static_cast<std::size_t>(i)];
    pointMoments(f.x, f.y, atom.moments);
    atom.weight = p.share;
    atom.index = i;
    partner[static_cast<std::size_t>(i)] = m > i ? m : -1;
    if (m > i) {
      const PatchPoint& q = patch.points[static_cast<std::size_t>(m)];
      const InFace& g = in_face[static_cast<std::size_t>(m)];
      double mq[kMomentCount];
      pointMoments(g.x, g.y, mq);
      const double fp = p.share / (p.share + q.share);
      for (int k = 0; k < kMomentCount; ++k) atom.moments[k] = fp * atom.moments[k] + (1 - fp) * mq[k];
      atom.weight = p.share + q.share;
    }
  }
  n = reuseOrReduce(patch, atoms, n, previous_count);
  // Atoms name points by their index in the full set: the kept points are gathered aside, then copied back.
  std::array<PatchPoint, kPatchSlots> kept;
  int count = 0;
  for (int a = 0; a < n; ++a) {
    const MomentAtom& atom = atoms[static_cast<std::size_t>(a)];
    const PatchPoint& p = patch.points[static_cast<std::size_t>(atom.index)];
    const int m = partner[static_cast<std::size_t>(atom.index)];
    const double q_share = m >= 0 ? patch.points[static_cast<std::size_t>(m)].share : 0.0;
    const double scale = atom.weight / (p.share + q_share);  // the atom keeps its points' ratio
    kept[static_cast<std::size_t>(count++)] = {p.on_face, p.share * scale, p.slot};
    if (m >= 0) {
      const PatchPoint& q = patch.points[static_cast<std::size_t>(m)];
      kept[static_cast<std::size_t>(count++)] = {q.on_face, q_share * scale, q.slot};
    }
  }
  std::copy(kept.begin(), kept.begin() + count, patch.points.begin());
  patch.count = count;
}

}  // namespace

FaceInSupport FaceInSupport::ofCylinder(const btTransform& tool_in_support, double half_height_m, double radius_m) {
  const btMatrix3x3& basis = tool_in_support.getBasis();
  FaceInSupport f;
  f.centre = tool_in_support * btVector3(0, 0, -half_height_m);
  f.u = basis.getColumn(0);
  f.v = basis.getColumn(1);
  f.axis = basis.getColumn(2);
  f.radius_m = radius_m;
  return f;
}

double FaceInSupport::lowestZ() const {
  return centre.z() - radius_m * std::sqrt(std::max(0.0, 1.0 - axis.z() * axis.z()));
}

bool facePatch(const FaceInSupport& face, const SupportRegion& region, Patch& out, bool reduce_crescent) {
  out.count = 0;
  const double lowest = face.lowestZ();
  const int previous_count = out.reduced_count;  // last step's selection, for a crescent's reduction below
  out.reduced_count = 0;
  if (face.axis.z() < kPatchMaxTiltCos || lowest < -kPatchMaxDepthM) return false;
  double start = 0, span = 0;
  if (lowest > 0 || !angularRange(face, region, start, span)) return true;  // no contact possible

  const int rays = span < 2 * kPi ? kPatchRays : kPatchRaysFull;
  const double dphi = span / rays, r = face.radius_m;
  const double cx = face.centre.x(), cy = face.centre.y(), C = cx * cx + cy * cy;
  double total_area = 0, centre_weight = 0;
  std::array<InFace, kPatchSlots> in_face;  // for the reduction
  auto add = [&](const btVector3& p, double weight, int slot, double cos_phi, double sin_phi, double rho) {
    if (weight <= 0) return;
    in_face[static_cast<std::size_t>(out.count)] = {rho * cos_phi / r, rho * sin_phi / r};
    out.points[static_cast<std::size_t>(out.count++)] = {p, weight, slot};
  };
  for (int j = 0; j < rays; ++j) {
    const double phi = start + (j + 0.5) * dphi;
    const double cos_phi = std::cos(phi), sin_phi = std::sin(phi);
    const btVector3 e = cos_phi * face.u + sin_phi * face.v;
    const double A = e.x() * e.x() + e.y() * e.y(), B = cx * e.x() + cy * e.y();
    // The ray's part inside the outer circle, then minus the hole.
    double lo = 0, hi = r, s1 = 0, s2 = 0;
    if (!circleRoots(A, B, C, region.outer_radius_m, s1, s2)) continue;
    lo = std::max(lo, s1);
    hi = std::min(hi, s2);
    if (hi <= lo) continue;
    Interval pieces[2] = {{lo, hi}, {0, 0}};
    int n = 1;
    double h1 = 0, h2 = 0;
    if (region.inner_radius_m > 0 && circleRoots(A, B, C, region.inner_radius_m, h1, h2)) {
      pieces[0] = {lo, std::min(hi, h1)};
      pieces[1] = {std::max(lo, h2), hi};
      n = 2;
    }
    for (int s = 0; s < n; ++s) {
      const double a = pieces[s].a, b = pieces[s].b;
      if (b - a <= 1e-12) continue;
      const double area = 0.5 * dphi * (b * b - a * a);
      const double centroid = 2.0 * (b * b * b - a * a * a) / (3.0 * (b * b - a * a));
      const double w_b = area * (centroid - a) / (b - a);
      total_area += area;
      add(face.centre + b * e, w_b, 4 * j + 2 * s + 1, cos_phi, sin_phi, b);
      if (a <= 1e-12) centre_weight += area - w_b;  // every ray's inner end is the face centre
      else add(face.centre + a * e, area - w_b, 4 * j + 2 * s, cos_phi, sin_phi, a);
    }
  }
  add(face.centre, centre_weight, kPatchSlots - 1, 1, 0, 0);
  for (int i = 0; i < out.count; ++i) out.points[static_cast<std::size_t>(i)].share /= total_area;
  if (reduce_crescent && rays == kPatchRays) reduceCrescent(out, in_face, rays, previous_count);
  return true;
}

void PatchManifolds::write(btDispatcher& dispatcher, const btCollisionObject* tool, const btCollisionObject* support,
                           const btTransform& support_world, const Patch& patch) {
  for (auto& w : warm_) w.valid = false;
  for (btPersistentManifold* m : manifolds_) {
    if (!m) continue;
    for (int p = 0; p < m->getNumContacts(); ++p) {
      const btManifoldPoint& pt = m->getContactPoint(p);
      if (pt.m_index1 >= 0 && pt.m_index1 < kPatchSlots)
        warm_[static_cast<std::size_t>(pt.m_index1)] = {pt.m_appliedImpulse, pt.m_appliedImpulseLateral1,
                                                        pt.m_appliedImpulseLateral2, true};
    }
    m->clearManifold();
  }
  const btVector3 normal = support_world.getBasis().getColumn(2);
  int n = 0;
  for (int i = 0; i < patch.count; ++i) {
    const PatchPoint& p = patch.points[static_cast<std::size_t>(i)];
    if (p.on_face.z() > 0) continue;  // a gap: the solver would skip it (contact processing threshold 0)
    btPersistentManifold*& m = manifolds_[static_cast<std::size_t>(n / 4)];
    if (!m) m = dispatcher.getNewManifold(tool, support);
    const btVector3 on_a = support_world * p.on_face;
    const btVector3 on_b = support_world * btVector3(p.on_face.x(), p.on_face.y(), 0);
    btManifoldPoint pt(tool->getWorldTransform().invXform(on_a), support->getWorldTransform().invXform(on_b), normal,
                       p.on_face.z());
    pt.m_positionWorldOnA = on_a;
    pt.m_positionWorldOnB = on_b;
    pt.m_index1 = p.slot;
    pt.m_partId1 = -1;
    shares_[static_cast<std::size_t>(n)] = p.share;
    pt.m_userPersistentData = &shares_[static_cast<std::size_t>(n)];
    const Warm& w = warm_[static_cast<std::size_t>(p.slot)];
    if (w.valid) {
      pt.m_appliedImpulse = w.normal;
      pt.m_appliedImpulseLateral1 = w.lateral1;
      pt.m_appliedImpulseLateral2 = w.lateral2;
    }
    m->addManifoldPoint(pt, false);
    ++n;
  }
}

void PatchManifolds::clear() {
  for (btPersistentManifold* m : manifolds_)
    if (m) m->clearManifold();
}

void PatchManifolds::release(btDispatcher& dispatcher) {
  for (btPersistentManifold*& m : manifolds_) {
    if (!m) continue;
    m->clearManifold();
    dispatcher.releaseManifold(m);
    m = nullptr;
  }
}

void PatchManifolds::appendTo(btManifoldArray& out) const {
  for (btPersistentManifold* m : manifolds_)
    if (m) out.push_back(m);
}

}  // namespace sim::detail
