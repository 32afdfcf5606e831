#include "crowned_cylinder_shape.hpp"

#include <cmath>

namespace sim::detail {

CrownedCylinderShape::CrownedCylinderShape(double radius_m, double half_height_m, double crown_radius_m,
                                           double margin_m)
    : radius_m_(radius_m), half_height_m_(half_height_m), crown_radius_m_(crown_radius_m) {
  m_shapeType = CUSTOM_CONVEX_SHAPE_TYPE;
  setMargin(margin_m);
  core_radius_ = radius_m - margin_m;
  core_top_z_ = half_height_m - margin_m;
  core_sphere_radius_ = crown_radius_m - margin_m;
  sphere_centre_z_ = -half_height_m + crown_radius_m;
  core_rim_z_ = sphere_centre_z_ - std::sqrt(core_sphere_radius_ * core_sphere_radius_ - core_radius_ * core_radius_);
  recalcLocalAabb();
}

double CrownedCylinderShape::crownHeightM() const {
  const double r = radius_m_, big_r = crown_radius_m_;
  return r * r / (big_r + std::sqrt(big_r * big_r - r * r));
}

btVector3 CrownedCylinderShape::localGetSupportingVertexWithoutMargin(const btVector3& v) const {
  // A solid of revolution: the support lies in the half-plane of the direction's radial part u.
  // Upwards: the top rim. Downwards: the point of the sphere whose normal is v, if it lies on the
  // cap (radius R s/|v| ≤ r); otherwise the bottom rim (maximising ρ s + z v_z along the cap profile
  // is a concave problem, so the stationary point or the boundary is the optimum).
  const double s = std::sqrt(v.x() * v.x() + v.y() * v.y());
  const double ux = s > 0 ? v.x() / s : 0.0, uy = s > 0 ? v.y() / s : 0.0;
  if (v.z() >= 0) return {core_radius_ * ux, core_radius_ * uy, core_top_z_};
  const double n = std::sqrt(s * s + v.z() * v.z());
  const double rho = core_sphere_radius_ * s / n;
  if (rho <= core_radius_) {
    const double k = core_sphere_radius_ / n;
    return {k * v.x(), k * v.y(), sphere_centre_z_ + k * v.z()};
  }
  return {core_radius_ * ux, core_radius_ * uy, core_rim_z_};
}

void CrownedCylinderShape::batchedUnitVectorGetSupportingVertexWithoutMargin(const btVector3* directions,
                                                                             btVector3* support, int count) const {
  for (int i = 0; i < count; ++i) support[i] = localGetSupportingVertexWithoutMargin(directions[i]);
}

void CrownedCylinderShape::calculateLocalInertia(btScalar mass, btVector3& inertia) const {
  const double r2 = radius_m_ * radius_m_, len = 2.0 * half_height_m_;
  const double across = mass * (3.0 * r2 + len * len) / 12.0;
  inertia.setValue(across, across, 0.5 * mass * r2);
}

}  // namespace sim::detail
