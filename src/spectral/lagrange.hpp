#pragma once
// Barycentric Lagrange interpolation on a fixed node set (Berrut & Trefethen 2004).
#include <Eigen/Core>

namespace vekta::spectral {

/// The Lagrange basis h_i of a node set, held through its barycentric weights.
class LagrangeBasis {
 public:
  explicit LagrangeBasis(const Eigen::VectorXd& nodes);

  int size() const { return static_cast<int>(nodes_.size()); }
  const Eigen::VectorXd& nodes() const { return nodes_; }
  const Eigen::VectorXd& barycentric_weights() const { return w_; }

  /// Interpolation matrix, shape [m, n]: row k holds h_i(y_k).
  Eigen::MatrixXd interpolation_matrix(const Eigen::VectorXd& y) const;
  /// Differentiation matrix at the nodes, shape [n, n]: D_ij = h_j'(x_i).
  Eigen::MatrixXd differentiation_matrix() const;
  /// Derivative matrix at points y, shape [m, n]: row k holds h_i'(y_k).
  Eigen::MatrixXd derivative_matrix(const Eigen::VectorXd& y) const;

 private:
  Eigen::VectorXd nodes_;
  Eigen::VectorXd w_;
};

}  // namespace vekta::spectral
