#pragma once
// Fewer points, same moments: weighted points in the plane reduced to a few of them, with non-negative
// weights, whose moments of order 0, 1 and 2 (Σw, Σwx, Σwy, Σwx², Σwxy, Σwy²) are those of the whole set
// (Carathéodory's theorem on the cone of the 6 moment vectors).
//
// Why: a compliant patch's points each push with their weight times an affine function of their position
// (the gap and its rate on a rigid face), and the solver couples them through the bodies' velocities, which
// are affine in position too. So the patch's resultant force and moment, on either body, depend on the
// weights only through these 6 moments: the reduced set carries the same wrench with fewer solver rows
// (lib/sim/src/flat_face_patch.hpp).
//
// What is reduced are atoms: a point, or a group of points whose weights keep their ratio (a mirror pair, so
// that a symmetric set stays symmetric). An atom enters with its weight and the weighted mean of its points'
// moment vectors. Atoms enter one at a time; whenever the held ones are linearly dependent (always at 7), a
// null vector z of their moment matrix moves the weights along w − t z, which keeps the moments, until the
// first weight reaches zero, and that atom leaves. At most 6 atoms stay, as many as the moment vectors' rank
// (4 for a mirror-symmetric set of pairs). Deterministic (a fixed order, no allocation).

namespace sim::detail {

constexpr int kMomentCount = 6;

struct MomentAtom {
  double moments[kMomentCount] = {};  ///< per unit weight; positions best scaled to about 1
  double weight = 0;                  ///< > 0
  int index = 0;                      ///< the caller's, carried through
};

/// The moment vector (1, x, y, x², xy, y²) of a point.
void pointMoments(double x, double y, double out[kMomentCount]);

/// Reduces atoms[0, n) in place; returns the number kept, in their order of entry, with their new weights.
int reduceToSecondMoments(MomentAtom* atoms, int n);

/// Gives atoms[0, k) (k ≤ 6) the weights whose moments are `target` (least squares). True when the weights
/// are all positive and the moments match within kMomentTolerance of target[0], the total weight; false
/// leaves the atoms as they were.
bool weightsForMoments(MomentAtom* atoms, int k, const double target[kMomentCount]);

/// The moments a reused set may miss, relative to the total weight (a mirror pair off by a face tilt of
/// 1e-3 rad misses about 1e-7).
constexpr double kMomentTolerance = 1e-6;

}  // namespace sim::detail
