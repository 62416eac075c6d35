#pragma once
// Test shapes of the membrane tests: an axis-aligned ellipsoid on the cube-sphere mesh, and the
// same surface with the interior of element 0 bulged out along its normals.
#include <Eigen/Core>
#include <cmath>

#include "geometry/reference_shape.hpp"
#include "geometry/surface_geometry.hpp"

namespace vekta::testing {

inline Eigen::Matrix3Xd ellipsoid(const geometry::SurfaceMesh& mesh, double a, double b, double c) {
  Eigen::Matrix3Xd x = geometry::place_shape(mesh, geometry::ReferenceShape::sphere(1.0),
                                             Eigen::Matrix3d::Identity());
  x.row(0) *= a;
  x.row(1) *= b;
  x.row(2) *= c;
  return x;
}

/// The interior nodes of element 0 moved out along their normals by amplitude · sin · sin: a
/// bump whose curvature changes by order 1, with kinks at the element's edges (positions stay
/// continuous; the normals of element 0 tilt there).
inline Eigen::Matrix3Xd bulged(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x,
                               double amplitude) {
  const geometry::SurfaceGeometry g = geometry::compute_first_order_geometry(mesh, x);
  Eigen::Matrix3Xd y = x;
  const int nb = mesh.n_b();
  for (int j = 1; j + 1 < nb; ++j)
    for (int i = 1; i + 1 < nb; ++i) {
      const int k = mesh.node(0, i, j);
      y.col(k) +=
          amplitude * std::sin(M_PI * i / (nb - 1)) * std::sin(M_PI * j / (nb - 1)) * g.n.col(k);
    }
  return y;
}

}  // namespace vekta::testing
