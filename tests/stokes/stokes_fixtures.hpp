#pragma once
// Shared helpers of the Stokes tests: meshes, shapes and error norms.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/reference_shape.hpp"
#include "geometry/surface_geometry.hpp"
#include "stokes/bie_solver.hpp"

namespace vekta::stokes_test {

inline Eigen::Matrix3Xd sphere_nodes(const geometry::SurfaceMesh& mesh, double radius = 1.0) {
  return geometry::place_shape(mesh, geometry::ReferenceShape::sphere(radius),
                               Eigen::Matrix3d::Identity());
}

inline Eigen::Matrix3Xd ellipsoid_nodes(const geometry::SurfaceMesh& mesh,
                                        const Eigen::Matrix3d& rotation) {
  return geometry::place_shape(mesh, geometry::ReferenceShape::ellipsoid(2.0, 1.0, 0.5), rotation);
}

/// Largest nodal error relative to the largest reference velocity.
inline double max_relative_error(const Eigen::Matrix3Xd& u, const Eigen::Matrix3Xd& ref) {
  return (u - ref).colwise().norm().maxCoeff() / ref.colwise().norm().maxCoeff();
}

inline stokes::LinearFlow rotation_flow(const Eigen::Vector3d& omega) {
  stokes::LinearFlow f;
  f.grad << 0, -omega(2), omega(1), omega(2), 0, -omega(0), -omega(1), omega(0), 0;  // Ω × x
  return f;
}

inline stokes::LinearFlow shear_flow() {  // u = (z, 0, 0)
  stokes::LinearFlow f;
  f.grad(0, 2) = 1.0;
  return f;
}

inline stokes::LinearFlow extension_flow() {  // u = (x, -y, 0)
  stokes::LinearFlow f;
  f.grad(0, 0) = 1.0;
  f.grad(1, 1) = -1.0;
  return f;
}

}  // namespace vekta::stokes_test
