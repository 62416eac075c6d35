#include "mechanics/reference_geometry.hpp"

#include <stdexcept>

#include "geometry/surface_geometry.hpp"

namespace vekta::mechanics {

ReferenceGeometry::ReferenceGeometry(const geometry::SurfaceMesh& mesh,
                                     const Eigen::Matrix3Xd& x_ref)
    : x_ref_(x_ref) {
  if (x_ref.cols() != mesh.n_nodes())
    throw std::invalid_argument("ReferenceGeometry: x_ref has the wrong number of nodes");
  geometry::SurfaceGeometry g = geometry::compute_first_order_geometry(mesh, x_ref);
  T1_ = std::move(g.t1);
  T2_ = std::move(g.t2);
  Tc1_ = std::move(g.tc1);
  Tc2_ = std::move(g.tc2);
  N_ = std::move(g.n);
  const int per = mesh.nodes_per_element();
  centroid_.resize(3, mesh.n_elements());
  for (int e = 0; e < mesh.n_elements(); ++e) centroid_.col(e) = x_ref.middleCols(e * per, per).rowwise().mean();
  const int nb = mesh.n_b();
  const Eigen::VectorXd& w = mesh.gll().weights;
  edge_length_ = Eigen::VectorXd::Zero(mesh.n_nodes());
  for (int e = 0; e < mesh.n_elements(); ++e)
    for (int j = 0; j < nb; ++j)
      for (int i = 0; i < nb; ++i) {
        const int c = mesh.node(e, i, j);
        const bool on_i = i == 0 || i == nb - 1, on_j = j == 0 || j == nb - 1;
        if (on_i && on_j)
          edge_length_(c) = 0.5 * w(0) * (T1_.col(c).norm() + T2_.col(c).norm());
        else if (on_i)
          edge_length_(c) = w(j) * T2_.col(c).norm();  // the edge ξ = ±1 runs along η
        else if (on_j)
          edge_length_(c) = w(i) * T1_.col(c).norm();
      }
}

}  // namespace vekta::mechanics
