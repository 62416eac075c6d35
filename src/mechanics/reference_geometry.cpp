#include "mechanics/reference_geometry.hpp"

#include <cmath>
#include <stdexcept>

#include "geometry/surface_geometry.hpp"

namespace vekta::mechanics {

Eigen::Matrix3Xd element_centroids(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x) {
  const int per = mesh.nodes_per_element();
  Eigen::Matrix3Xd c(3, mesh.n_elements());
  for (int e = 0; e < mesh.n_elements(); ++e)
    c.col(e) = x.middleCols(e * per, per).rowwise().mean();
  return c;
}

Fold signed_fold(const Eigen::Matrix3Xd& n, const Eigen::Matrix3Xd& centroid, int per, int a,
                 int b) {
  Fold f;
  f.jump = n.col(a) - n.col(b);
  const Eigen::Vector3d dc = centroid.col(a / per) - centroid.col(b / per);
  f.separation = dc.norm();
  f.u = dc / f.separation;
  f.psi = f.jump.dot(f.u);
  return f;
}

Director node_director(const geometry::SurfaceMesh& mesh, const geometry::SurfaceGeometry& g) {
  Director d;
  d.n = g.n;
  d.length = Eigen::VectorXd::Ones(g.n.cols());
  for (const std::vector<int>& group : mesh.coincident_groups()) {
    double m[3] = {0.0, 0.0, 0.0};
    for (const int c : group)
      for (int r = 0; r < 3; ++r) m[r] += g.n(r, c);
    const double length = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    for (const int c : group) {
      for (int r = 0; r < 3; ++r) d.n(r, c) = m[r] / length;
      d.length(c) = length;
    }
  }
  d.d1 = mesh.d_xi(d.n);
  d.d2 = mesh.d_eta(d.n);
  return d;
}

double director_mean_curvature(const geometry::SurfaceGeometry& g, const Director& d,
                               Eigen::Index c) {
  return 0.5 * (g.tc1.col(c).dot(d.d1.col(c)) + g.tc2.col(c).dot(d.d2.col(c)));
}

ReferenceGeometry::ReferenceGeometry(const geometry::SurfaceMesh& mesh,
                                     const Eigen::Matrix3Xd& x_ref)
    : x_ref_(x_ref) {
  if (x_ref.cols() != mesh.n_nodes())
    throw std::invalid_argument("ReferenceGeometry: x_ref has the wrong number of nodes");
  geometry::SurfaceGeometry g = geometry::compute_first_order_geometry(mesh, x_ref);
  const Director director = node_director(mesh, g);
  H_.resize(mesh.n_nodes());
  for (Eigen::Index c = 0; c < H_.size(); ++c) H_(c) = director_mean_curvature(g, director, c);
  T1_ = std::move(g.t1);
  T2_ = std::move(g.t2);
  Tc1_ = std::move(g.tc1);
  Tc2_ = std::move(g.tc2);
  const int nb = mesh.n_b();
  const Eigen::VectorXd& w = mesh.gll().weights;
  Eigen::VectorXd edge_length = Eigen::VectorXd::Zero(mesh.n_nodes());
  for (int e = 0; e < mesh.n_elements(); ++e)
    for (int j = 0; j < nb; ++j)
      for (int i = 0; i < nb; ++i) {
        const int c = mesh.node(e, i, j);
        const bool on_i = i == 0 || i == nb - 1, on_j = j == 0 || j == nb - 1;
        if (on_i && on_j)
          edge_length(c) = 0.5 * w(0) * (T1_.col(c).norm() + T2_.col(c).norm());
        else if (on_i)
          edge_length(c) = w(j) * T2_.col(c).norm();  // the edge ξ = ±1 runs along η
        else if (on_j)
          edge_length(c) = w(i) * T1_.col(c).norm();
      }
  const int per = mesh.nodes_per_element();
  const Eigen::Matrix3Xd centroid = element_centroids(mesh, x_ref);
  for (const std::vector<int>& group : mesh.coincident_groups())
    for (size_t i = 0; i < group.size(); ++i)
      for (size_t j = i + 1; j < group.size(); ++j) {
        const int a = group[i], b = group[j];
        hinge_pairs_.push_back({a, b, 0.5 * (edge_length(a) + edge_length(b)),
                                signed_fold(g.n, centroid, per, a, b).psi});
      }
}

}  // namespace vekta::mechanics
