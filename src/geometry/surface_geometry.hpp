#pragma once
// Differential geometry of a spectral surface at every basis node (dissertation §2.1).
#include <Eigen/Core>

#include "geometry/surface_mesh.hpp"
#include "geometry/surface_quadrature.hpp"

namespace vekta::geometry {

/// Geometry at each node; every field has one column per node (layout of SurfaceMesh).
/// Sign convention: n is the outward normal, b_ab = x_{,ab} · n, and the mean curvature is
/// H = -½ a^{ab} b_ab = ½ ∇s·n, so a sphere of radius R has H = 1/R and K = 1/R².
struct SurfaceGeometry {
  Eigen::Matrix3Xd t1, t2;      // covariant tangents t_a = dx/dθ^a, shape [3, N]
  Eigen::Matrix3Xd n;           // outward unit normal, shape [3, N]
  Eigen::Matrix3Xd tc1, tc2;    // contravariant base t^a, t^a · t_b = δ^a_b, shape [3, N]
  Eigen::Matrix3Xd metric;      // rows a_11, a_12, a_22, shape [3, N]
  Eigen::Matrix3Xd metric_inv;  // rows a^11, a^12, a^22, shape [3, N]
  Eigen::Matrix3Xd curv;        // rows b_11, b_12, b_22, shape [3, N]
  Eigen::VectorXd H, K;         // mean and Gaussian curvature, shape [N]
  Eigen::VectorXd jacobian;     // sqrt(a) = |t_1 x t_2|, so dS = sqrt(a) dξ dη, shape [N]
  Eigen::VectorXd dS;           // quadrature weight w_i w_j sqrt(a) of each node, shape [N]
};

/// Geometry of the surface with node positions `x` (shape [3, N]) on `mesh`.
SurfaceGeometry compute_geometry(const SurfaceMesh& mesh, const Eigen::Matrix3Xd& x);

/// Only tangents, normal, metric and dS (no second derivatives): what integration needs.
SurfaceGeometry compute_first_order_geometry(const SurfaceMesh& mesh, const Eigen::Matrix3Xd& x);

/// First-order geometry at the Gauss-Legendre points of `quad` (fields in its layout).
SurfaceGeometry compute_quadrature_geometry(const SurfaceQuadrature& quad,
                                            const Eigen::Matrix3Xd& x);

/// First-order geometry from tangents and parametric weights, any layout.
SurfaceGeometry first_order_from_tangents(Eigen::Matrix3Xd t1, Eigen::Matrix3Xd t2,
                                          const Eigen::VectorXd& parametric_weights);

}  // namespace vekta::geometry
