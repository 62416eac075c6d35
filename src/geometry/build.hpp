#pragma once
#include <Eigen/Core>

#include "geometry/reference_shape.hpp"
#include "geometry/surface_mesh.hpp"

namespace vekta::geometry {

/// Node positions of `shape` on `mesh`, rotated by `rotation`: shape [3, N].
Eigen::Matrix3Xd place_shape(const SurfaceMesh& mesh, const ReferenceShape& shape,
                             const Eigen::Matrix3d& rotation);

}  // namespace vekta::geometry
