#pragma once
// Reference (stress-free) shapes, as maps from the unit sphere (docs/method.md §2).
#include <Eigen/Core>
#include <string>

#include "core/names.hpp"
#include "core/units.hpp"
#include "geometry/surface_mesh.hpp"

namespace vekta::geometry {

enum class ShapeKind { sphere, ellipsoid, biconcave, biconcave_swollen };

inline constexpr auto kShapeNames =
    names::table<ShapeKind>({{ShapeKind::sphere, "sphere"},
                             {ShapeKind::ellipsoid, "ellipsoid"},
                             {ShapeKind::biconcave, "biconcave"},
                             {ShapeKind::biconcave_swollen, "biconcave_swollen"}});
inline std::string to_string(ShapeKind kind) {
  return std::string(names::name_of(kShapeNames, kind));
}
bool is_erythrocyte(ShapeKind kind);

/// Evans & Fung 1972 half-thickness f(r) = ½ sqrt(1-(r/R0)²) (C0 + C2 (r/R0)² + C4 (r/R0)⁴).
struct EvansFung {
  double R0_um, C0_um, C2_um, C4_um;
  static EvansFung normal();   // 300 mOsm [EvansFung1972]
  static EvansFung swollen();  // 217 mOsm [EvansFung1972]
  double half_thickness_um(double r_um) const;
  /// Enclosed volume 4π ∫_0^R0 f(r) r dr, by adaptive Gauss-Kronrod quadrature (Boost.Math).
  double volume_um3() const;
  /// Surface area 2 ∫_0^R0 2πr sqrt(1 + f'(r)²) dr, by the same quadrature.
  double area_um2() const;
  /// Radius of the sphere of equal volume, (3V/4π)^{1/3}.
  double a_eq_um() const;
};

/// A reference shape with its length scales: maps unit-sphere points to positions expressed in
/// the run's length unit (`scales.unit_um` for erythrocytes, the radius for spheres).
class ReferenceShape {
 public:
  static ReferenceShape sphere(double radius = 1.0);
  static ReferenceShape ellipsoid(double a, double b, double c);
  /// An Evans-Fung disc, axis along z, in the length unit `unit` of the run.
  static ReferenceShape erythrocyte(ShapeKind kind, units::ErythrocyteLength unit);

  ShapeKind kind() const { return kind_; }
  Eigen::Vector3d map(const Eigen::Vector3d& unit_sphere_point) const;
  /// Length scales of an erythrocyte (a_eq, R0 and the run's unit, µm); unit scales otherwise.
  const units::LengthScales& scales() const { return scales_; }

 private:
  ShapeKind kind_ = ShapeKind::sphere;
  Eigen::Vector3d axes_ = Eigen::Vector3d::Ones();  // sphere / ellipsoid semi-axes
  EvansFung disc_{};
  units::LengthScales scales_{};
};

/// Rotation by `tilt_deg` about y that takes the x axis towards +z (the shear plane is xz).
Eigen::Matrix3d tilt_in_shear_plane(double tilt_deg);
/// Rotation by `roll_deg` about the flow axis x that takes y towards +z: out of the shear plane.
Eigen::Matrix3d roll_about_flow_axis(double roll_deg);
/// The tilt, then the roll.
Eigen::Matrix3d tilt_and_roll(double tilt_deg, double roll_deg);

/// Node positions of `shape` on `mesh`, rotated by `rotation`: shape [3, N].
Eigen::Matrix3Xd place_shape(const SurfaceMesh& mesh, const ReferenceShape& shape,
                             const Eigen::Matrix3d& rotation);

}  // namespace vekta::geometry
