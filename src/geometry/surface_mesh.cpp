#include "geometry/surface_mesh.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "spectral/lagrange.hpp"

namespace vekta::geometry {

SurfaceMesh::SurfaceMesh(Topology topology, int n_b) : topology_(std::move(topology)), n_b_(n_b) {
  if (n_b < 3 || n_b > 40)
    throw std::invalid_argument("SurfaceMesh: N_B must be in [3, 40], got " + std::to_string(n_b));
  gll_ = spectral::gauss_lobatto_legendre(n_b);
  diff_ = spectral::LagrangeBasis(gll_.nodes).differentiation_matrix();

  const int n = n_nodes();
  sphere_nodes_.resize(3, n);
  param_w_.resize(n);
  for (int e = 0; e < n_elements(); ++e)
    for (int j = 0; j < n_b; ++j)
      for (int i = 0; i < n_b; ++i) {
        sphere_nodes_.col(node(e, i, j)) =
            topology_.unit_sphere_point(e, gll_.nodes(i), gll_.nodes(j));
        param_w_(node(e, i, j)) = gll_.weights(i) * gll_.weights(j);
      }

  // Coincident nodes lie on element boundaries; pair them by position on the unit sphere.
  std::vector<int> boundary;
  for (int e = 0; e < n_elements(); ++e)
    for (int j = 0; j < n_b; ++j)
      for (int i = 0; i < n_b; ++i)
        if (i == 0 || j == 0 || i == n_b - 1 || j == n_b - 1) boundary.push_back(node(e, i, j));
  std::sort(boundary.begin(), boundary.end(),
            [this](int a, int b) { return sphere_nodes_(0, a) < sphere_nodes_(0, b); });
  constexpr double kSameNode = 1e-10;  // unit-sphere distance below which nodes coincide
  node_group_.assign(static_cast<size_t>(n), -1);
  for (size_t a = 0; a < boundary.size(); ++a) {
    const int na = boundary[a];
    for (size_t b = a + 1; b < boundary.size(); ++b) {
      const int nb = boundary[b];
      if (sphere_nodes_(0, nb) - sphere_nodes_(0, na) > kSameNode) break;
      if ((sphere_nodes_.col(na) - sphere_nodes_.col(nb)).norm() > kSameNode) continue;
      int& ga = node_group_[static_cast<size_t>(na)];
      int& gb = node_group_[static_cast<size_t>(nb)];
      if (ga < 0 && gb < 0) {
        ga = gb = static_cast<int>(groups_.size());
        groups_.push_back({na, nb});
      } else if (ga < 0) {
        ga = gb;
        groups_[static_cast<size_t>(gb)].push_back(na);
      } else if (gb < 0) {
        gb = ga;
        groups_[static_cast<size_t>(ga)].push_back(nb);
      }
    }
  }
  for (auto& g : groups_) std::sort(g.begin(), g.end());
}

void SurfaceMesh::average_coincident(Eigen::Ref<Eigen::MatrixXd> field) const {
  for (const auto& g : groups_) {
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(field.rows());
    for (int k : g) mean += field.col(k);
    mean /= static_cast<double>(g.size());
    for (int k : g) field.col(k) = mean;
  }
}

double SurfaceMesh::coincident_mismatch(const Eigen::Ref<const Eigen::MatrixXd>& field) const {
  double worst = 0.0;
  for (const auto& g : groups_)
    for (size_t a = 1; a < g.size(); ++a)
      worst = std::max(worst, (field.col(g[a]) - field.col(g[0])).cwiseAbs().maxCoeff());
  return worst;
}

Eigen::MatrixXd SurfaceMesh::d_xi(const Eigen::Ref<const Eigen::MatrixXd>& field) const {
  // Per element and per eta-line j, the block [k, N_B] (columns i) times D^T.
  const Eigen::Index k = field.rows();
  Eigen::MatrixXd out(k, field.cols());
  const Eigen::MatrixXd dt = diff_.transpose();
  for (int e = 0; e < n_elements(); ++e)
    for (int j = 0; j < n_b_; ++j) {
      const int c0 = node(e, 0, j);
      out.middleCols(c0, n_b_).noalias() = field.middleCols(c0, n_b_) * dt;
    }
  return out;
}

Eigen::MatrixXd SurfaceMesh::d_eta(const Eigen::Ref<const Eigen::MatrixXd>& field) const {
  // Per element, the block seen as [k N_B, N_B] (row r + k i, column j) times D^T.
  const Eigen::Index k = field.rows();
  Eigen::MatrixXd in = field;  // contiguous copy for the reshaped view
  Eigen::MatrixXd out(k, field.cols());
  const Eigen::MatrixXd dt = diff_.transpose();
  const Eigen::Index block = k * n_b_;
  for (int e = 0; e < n_elements(); ++e) {
    const Eigen::Index offset = static_cast<Eigen::Index>(node(e, 0, 0)) * k;
    Eigen::Map<const Eigen::MatrixXd> src(in.data() + offset, block, n_b_);
    Eigen::Map<Eigen::MatrixXd> dst(out.data() + offset, block, n_b_);
    dst.noalias() = src * dt;
  }
  return out;
}

}  // namespace vekta::geometry
