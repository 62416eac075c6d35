#pragma once
// Triangulation of a spectral surface for drawing: each element sampled on a uniform
// parametric grid through its Lagrange interpolant (dissertation §2.1, eq. 2.1).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "geometry/surface_mesh.hpp"

namespace vekta::render {

/// Vertices element-major: vertex (e, k, l) with k along xi, l along eta is
/// e (m+1)^2 + k + (m+1) l on the (m+1) x (m+1) grid xi_k = -1 + 2k/m.
struct TriangleMesh {
  Eigen::Matrix3Xd position;         // shape [3, V], solver unit
  Eigen::Matrix3Xd normal;           // outward unit normal t_xi x t_eta / |.|, shape [3, V]
  Eigen::VectorXd value;             // interpolated scalar field, shape [V] (0 when absent)
  std::vector<std::uint32_t> index;  // triangles, 3 per triangle, counter-clockwise seen from n
};

/// Sample the surface with node positions `x` (shape [3, N], SurfaceMesh layout) and node
/// field `field` (shape [N], or empty) on an m x m grid of cells per element. Coincident nodes
/// are averaged first, so shared element edges give coincident samples (no cracks).
TriangleMesh triangulate(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x,
                         const Eigen::VectorXd& field, int m);

/// Largest distance between samples of one element edge and the nearest sample of another
/// element on the same point, over all shared edges: 0 up to round-off for a closed mesh.
double edge_sample_mismatch(const TriangleMesh& tri, int n_elements, int m);

/// Axis-aligned bounds of the vertices.
struct Bounds {
  Eigen::Vector3d lo, hi;
  Eigen::Vector3d centre() const { return 0.5 * (lo + hi); }
  Eigen::Vector3d extent() const { return hi - lo; }
  void include(const Bounds& other);
};
Bounds bounds(const Eigen::Matrix3Xd& points);

}  // namespace vekta::render
