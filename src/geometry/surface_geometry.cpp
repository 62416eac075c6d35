#include "geometry/surface_geometry.hpp"

#include <Eigen/Geometry>

namespace vekta::geometry {

SurfaceGeometry compute_first_order_geometry(const SurfaceMesh& mesh, const Eigen::Matrix3Xd& x) {
  return first_order_from_tangents(mesh.d_xi(x), mesh.d_eta(x), mesh.parametric_weights());
}

SurfaceGeometry compute_quadrature_geometry(const SurfaceQuadrature& quad,
                                            const Eigen::Matrix3Xd& x) {
  return first_order_from_tangents(quad.d_xi(x), quad.d_eta(x), quad.parametric_weights());
}

SurfaceGeometry first_order_from_tangents(Eigen::Matrix3Xd t1, Eigen::Matrix3Xd t2,
                                          const Eigen::VectorXd& parametric_weights) {
  SurfaceGeometry g;
  g.t1 = std::move(t1);
  g.t2 = std::move(t2);
  const Eigen::Index n = g.t1.cols();
  g.n.resize(3, n);
  g.tc1.resize(3, n);
  g.tc2.resize(3, n);
  g.metric.resize(3, n);
  g.metric_inv.resize(3, n);
  g.jacobian.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Vector3d a1 = g.t1.col(k), a2 = g.t2.col(k);
    const Eigen::Vector3d c = a1.cross(a2);
    const double jac = c.norm();
    g.jacobian(k) = jac;
    g.n.col(k) = c / jac;
    const double a11 = a1.dot(a1), a12 = a1.dot(a2), a22 = a2.dot(a2);
    const double det = a11 * a22 - a12 * a12;  // = jac^2
    g.metric.col(k) << a11, a12, a22;
    g.metric_inv.col(k) << a22 / det, -a12 / det, a11 / det;
    // t^a = a^{ab} t_b
    g.tc1.col(k) = (a22 * a1 - a12 * a2) / det;
    g.tc2.col(k) = (-a12 * a1 + a11 * a2) / det;
  }
  g.dS = parametric_weights.cwiseProduct(g.jacobian);
  return g;
}

SurfaceGeometry compute_geometry(const SurfaceMesh& mesh, const Eigen::Matrix3Xd& x) {
  SurfaceGeometry g = compute_first_order_geometry(mesh, x);
  const Eigen::MatrixXd x11 = mesh.d_xi(g.t1);
  const Eigen::MatrixXd x12 = mesh.d_eta(g.t1);
  const Eigen::MatrixXd x22 = mesh.d_eta(g.t2);
  const Eigen::Index n = x.cols();
  g.curv.resize(3, n);
  g.H.resize(n);
  g.K.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Vector3d nk = g.n.col(k);
    const double b11 = x11.col(k).dot(nk), b12 = x12.col(k).dot(nk), b22 = x22.col(k).dot(nk);
    g.curv.col(k) << b11, b12, b22;
    const auto ai = g.metric_inv.col(k);
    g.H(k) = -0.5 * (ai(0) * b11 + 2.0 * ai(1) * b12 + ai(2) * b22);
    const double deta = g.metric(0, k) * g.metric(2, k) - g.metric(1, k) * g.metric(1, k);
    g.K(k) = (b11 * b22 - b12 * b12) / deta;
  }
  return g;
}

}  // namespace vekta::geometry
