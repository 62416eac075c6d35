#include "render/triangulation.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

#include "spectral/lagrange.hpp"

namespace vekta::render {

namespace {

/// One element's nodal values of component c as a matrix V(i, j), shape [N_B, N_B].
Eigen::MatrixXd element_values(const geometry::SurfaceMesh& mesh, const Eigen::MatrixXd& f, int e,
                               int c) {
  const int nb = mesh.n_b();
  Eigen::MatrixXd v(nb, nb);
  for (int j = 0; j < nb; ++j)
    for (int i = 0; i < nb; ++i) v(i, j) = f(c, mesh.node(e, i, j));
  return v;
}

void add_triangles(std::vector<std::uint32_t>& index, int e, int m) {
  const auto v = [&](int k, int l) {
    return static_cast<std::uint32_t>(e * (m + 1) * (m + 1) + k + (m + 1) * l);
  };
  for (int l = 0; l < m; ++l)
    for (int k = 0; k < m; ++k) {
      index.insert(index.end(), {v(k, l), v(k + 1, l), v(k + 1, l + 1)});
      index.insert(index.end(), {v(k, l), v(k + 1, l + 1), v(k, l + 1)});
    }
}

}  // namespace

TriangleMesh triangulate(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x,
                         const Eigen::VectorXd& field, int m) {
  const bool has_field = field.size() == mesh.n_nodes();
  Eigen::MatrixXd f(has_field ? 4 : 3, mesh.n_nodes());
  f.topRows(3) = x;
  if (has_field) f.row(3) = field.transpose();
  mesh.average_coincident(f);  // dissertation eq. 3.7: shared edges become identical

  const spectral::LagrangeBasis basis(mesh.gll().nodes);
  const Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(m + 1, -1.0, 1.0);
  const Eigen::MatrixXd P = basis.interpolation_matrix(y);  // shape [m+1, N_B]
  const Eigen::MatrixXd D = basis.derivative_matrix(y);     // shape [m+1, N_B]
  const int per = (m + 1) * (m + 1);

  TriangleMesh tri;
  tri.position.resize(3, mesh.n_elements() * per);
  tri.normal.resize(3, mesh.n_elements() * per);
  tri.value = Eigen::VectorXd::Zero(mesh.n_elements() * per);
  for (int e = 0; e < mesh.n_elements(); ++e) {
    Eigen::Matrix3Xd t1(3, per), t2(3, per);
    for (int c = 0; c < f.rows(); ++c) {
      const Eigen::MatrixXd V = element_values(mesh, f, e, c);
      // x(xi_k, eta_l) = sum_ij h_i(xi_k) h_j(eta_l) V_ij, and its xi, eta derivatives.
      const Eigen::MatrixXd val = P * V * P.transpose();
      const Eigen::MatrixXd dxi = D * V * P.transpose(), deta = P * V * D.transpose();
      for (int l = 0; l <= m; ++l)
        for (int k = 0; k <= m; ++k) {
          const int s = k + (m + 1) * l, g = e * per + s;
          if (c == 3) {
            tri.value(g) = val(k, l);
            continue;
          }
          tri.position(c, g) = val(k, l);
          t1(c, s) = dxi(k, l);
          t2(c, s) = deta(k, l);
        }
    }
    for (int s = 0; s < per; ++s)
      tri.normal.col(e * per + s) = t1.col(s).cross(t2.col(s)).normalized();
    add_triangles(tri.index, e, m);
  }
  return tri;
}

double edge_sample_mismatch(const TriangleMesh& tri, int n_elements, int m) {
  // Boundary samples of every element; each must coincide with a sample of another element.
  const int per = (m + 1) * (m + 1);
  std::vector<int> boundary;
  for (int e = 0; e < n_elements; ++e)
    for (int l = 0; l <= m; ++l)
      for (int k = 0; k <= m; ++k)
        if (k == 0 || l == 0 || k == m || l == m) boundary.push_back(e * per + k + (m + 1) * l);
  double worst = 0.0;
  for (int a : boundary) {
    double nearest = std::numeric_limits<double>::infinity();
    for (int b : boundary)
      if (a / per != b / per)
        nearest = std::min(nearest, (tri.position.col(a) - tri.position.col(b)).norm());
    worst = std::max(worst, nearest);
  }
  return worst;
}

void Bounds::include(const Bounds& other) {
  lo = lo.cwiseMin(other.lo);
  hi = hi.cwiseMax(other.hi);
}

Bounds bounds(const Eigen::Matrix3Xd& points) {
  return {points.rowwise().minCoeff(), points.rowwise().maxCoeff()};
}

}  // namespace vekta::render
