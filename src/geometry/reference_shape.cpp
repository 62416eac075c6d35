#include "geometry/reference_shape.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vekta::geometry {

bool is_erythrocyte(ShapeKind kind) {
  return kind == ShapeKind::biconcave || kind == ShapeKind::biconcave_swollen;
}

EvansFung EvansFung::normal() {
  return {3.91, 0.81, 7.83, -4.39};
}
EvansFung EvansFung::swollen() {
  return {3.80, 2.10, 7.58, -5.59};
}

double EvansFung::half_thickness_um(double r_um) const {
  const double rho2 = (r_um / R0_um) * (r_um / R0_um);
  return 0.5 * std::sqrt(std::max(0.0, 1.0 - rho2)) * (C0_um + C2_um * rho2 + C4_um * rho2 * rho2);
}

double EvansFung::volume_um3() const {
  // V = 2 ∫_0^R0 f(r) 2πr dr; substitute r = R0 sin(θ) to remove the square-root end point.
  auto integrand = [this](double theta) {
    const double r = R0_um * std::sin(theta);
    return 4.0 * std::numbers::pi * half_thickness_um(r) * r * R0_um * std::cos(theta);
  };
  return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
      integrand, 0.0, std::numbers::pi / 2.0, 15, 1e-15);
}

double EvansFung::area_um2() const {
  // With r = R0 sin(θ): sqrt(1 + f'²) dr = R0 sqrt(cos²θ + (f' cos θ)²) dθ, and
  // f'(r) cos θ = (1/2R0) [-ρ P(ρ²) + cos²θ (2 C2 ρ + 4 C4 ρ³)] is smooth (ρ = sin θ).
  auto integrand = [this](double theta) {
    const double rho = std::sin(theta), c = std::cos(theta);
    const double P = C0_um + C2_um * rho * rho + C4_um * rho * rho * rho * rho;
    const double fc =
        (-rho * P + c * c * (2.0 * C2_um * rho + 4.0 * C4_um * rho * rho * rho)) / (2.0 * R0_um);
    return 4.0 * std::numbers::pi * R0_um * rho * R0_um * std::sqrt(c * c + fc * fc);
  };
  return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
      integrand, 0.0, std::numbers::pi / 2.0, 15, 1e-15);
}

double EvansFung::a_eq_um() const {
  return std::cbrt(3.0 * volume_um3() / (4.0 * std::numbers::pi));
}

ReferenceShape ReferenceShape::sphere(double radius) {
  ReferenceShape s;
  s.kind_ = ShapeKind::sphere;
  s.axes_ = Eigen::Vector3d::Constant(radius);
  return s;
}

ReferenceShape ReferenceShape::ellipsoid(double a, double b, double c) {
  ReferenceShape s;
  s.kind_ = ShapeKind::ellipsoid;
  s.axes_ = {a, b, c};
  return s;
}

ReferenceShape ReferenceShape::erythrocyte(ShapeKind kind, units::ErythrocyteLength unit) {
  if (!is_erythrocyte(kind)) throw std::invalid_argument("ReferenceShape: not an erythrocyte");
  ReferenceShape s;
  s.kind_ = kind;
  s.disc_ = kind == ShapeKind::biconcave ? EvansFung::normal() : EvansFung::swollen();
  s.scales_.a_eq_um = s.disc_.a_eq_um();
  s.scales_.R0_um = s.disc_.R0_um;
  s.scales_.unit_um = unit == units::ErythrocyteLength::a_eq ? s.scales_.a_eq_um : s.scales_.R0_um;
  return s;
}

Eigen::Vector3d ReferenceShape::map(const Eigen::Vector3d& p) const {
  if (!is_erythrocyte(kind_)) return axes_.cwiseProduct(p);
  // (x,y,z) -> (R0 x, R0 y, z (C0 + C2 ρ² + C4 ρ⁴)/2), ρ² = x²+y²: on the unit sphere
  // |z| = sqrt(1-ρ²), so this reproduces f(r) exactly and is smooth (docs/method.md §2).
  const double rho2 = p.x() * p.x() + p.y() * p.y();
  const double f = 0.5 * (disc_.C0_um + disc_.C2_um * rho2 + disc_.C4_um * rho2 * rho2);
  return Eigen::Vector3d(disc_.R0_um * p.x(), disc_.R0_um * p.y(), f * p.z()) / scales_.unit_um;
}

Eigen::Matrix3d tilt_in_shear_plane(double tilt_deg) {
  const double a = tilt_deg * std::numbers::pi / 180.0;
  Eigen::Matrix3d R;
  // x -> (cos a, 0, sin a), z -> (-sin a, 0, cos a), y fixed.
  R << std::cos(a), 0.0, -std::sin(a), 0.0, 1.0, 0.0, std::sin(a), 0.0, std::cos(a);
  return R;
}

Eigen::Matrix3d roll_about_flow_axis(double roll_deg) {
  const double b = roll_deg * std::numbers::pi / 180.0;
  Eigen::Matrix3d R;
  // y -> (0, cos b, sin b), z -> (0, -sin b, cos b), x fixed.
  R << 1.0, 0.0, 0.0, 0.0, std::cos(b), -std::sin(b), 0.0, std::sin(b), std::cos(b);
  return R;
}

Eigen::Matrix3d tilt_and_roll(double tilt_deg, double roll_deg) {
  return roll_about_flow_axis(roll_deg) * tilt_in_shear_plane(tilt_deg);
}

Eigen::Matrix3Xd place_shape(const SurfaceMesh& mesh, const ReferenceShape& shape,
                             const Eigen::Matrix3d& rotation) {
  Eigen::Matrix3Xd x(3, mesh.n_nodes());
  for (int k = 0; k < mesh.n_nodes(); ++k)
    x.col(k) = rotation * shape.map(mesh.unit_sphere_nodes().col(k));
  return x;
}

}  // namespace vekta::geometry
