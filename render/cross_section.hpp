#pragma once
// The outline of a triangulated surface in a coordinate plane.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "render/triangulation.hpp"

namespace vekta::render {

/// Segments of the intersection of the surface with the plane y = 0: for each triangle whose
/// vertices straddle the plane, the two edge points where the linear interpolant of y vanishes.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> cross_section_y0(const TriangleMesh& tri);

}  // namespace vekta::render
