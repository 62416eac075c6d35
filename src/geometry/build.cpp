#include "geometry/build.hpp"

namespace vekta::geometry {

Eigen::Matrix3Xd place_shape(const SurfaceMesh& mesh, const ReferenceShape& shape,
                             const Eigen::Matrix3d& rotation) {
  Eigen::Matrix3Xd x(3, mesh.n_nodes());
  for (int k = 0; k < mesh.n_nodes(); ++k)
    x.col(k) = rotation * shape.map(mesh.unit_sphere_nodes().col(k));
  return x;
}

}  // namespace vekta::geometry
