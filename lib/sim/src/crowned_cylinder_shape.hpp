#pragma once
// A cylinder whose bottom end face is a shallow spherical cap (a crowned peg end), as a Bullet convex
// shape with an analytic support mapping, so GJK/EPA see the exact curved surface.
//
// Why: a flat end face resting on a flat support is a statically indeterminate contact; Bullet carries
// it on a persistent manifold of up to four GJK points whose positions (and so the centre of pressure
// and the torque at the wrist) depend on the history of the contact, not on physics. A crowned face
// touches a plane at one point (directly below the sphere's centre) and an edge at the point of the edge
// nearest the axis, so the wrench it transmits is determined by the geometry.
#include <btBulletCollisionCommon.h>

namespace sim::detail {

/// Body frame: the cylinder's centre, axis z; the cap's apex is at z = -half_height_m on the axis and
/// the sphere's centre at z = -half_height_m + crown_radius_m. The margin-inflated surface is the nominal
/// one (the core is shrunk by the margin; the cap keeps its centre, so the inflated cap is exact).
class CrownedCylinderShape : public btConvexInternalAabbCachingShape {
 public:
  CrownedCylinderShape(double radius_m, double half_height_m, double crown_radius_m, double margin_m);

  btVector3 localGetSupportingVertexWithoutMargin(const btVector3& direction) const override;
  void batchedUnitVectorGetSupportingVertexWithoutMargin(const btVector3* directions, btVector3* support,
                                                         int count) const override;
  /// A solid cylinder's inertia (the cap removes < 1 % of the volume of a realistic peg).
  void calculateLocalInertia(btScalar mass, btVector3& inertia) const override;
  const char* getName() const override { return "CrownedCylinder"; }
  int getNumPreferredPenetrationDirections() const override { return 0; }
  void getPreferredPenetrationDirection(int, btVector3&) const override {}

  /// How far the rim of the end face stands above the apex: r² / (R + sqrt(R² - r²)).
  double crownHeightM() const;
  /// The cap's sphere (body frame) and radius (margin included). The whole shape lies inside that
  /// ball when R ≥ h + r²/(4h) (the top rim's distance from the centre is then ≤ R): a cheap bound.
  btVector3 capCentre() const { return {0, 0, sphere_centre_z_}; }
  double capRadiusM() const { return crown_radius_m_; }
  double radiusM() const { return radius_m_; }
  double halfHeightM() const { return half_height_m_; }
  bool containedInCapBall() const {
    return crown_radius_m_ >= half_height_m_ + radius_m_ * radius_m_ / (4.0 * half_height_m_);
  }

 private:
  double radius_m_, half_height_m_, crown_radius_m_;
  // Core (margin-shrunk) geometry.
  double core_radius_, core_top_z_, core_sphere_radius_, sphere_centre_z_, core_rim_z_;
};

}  // namespace sim::detail
