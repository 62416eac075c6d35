#pragma once
// The fixed parametric structure of a spectral surface: topology, GLL basis, coincident nodes.
//
// Layout of every surface field (written once, used everywhere): an Eigen matrix with one
// column per basis node, shape [k, N_E * N_B^2]. Node (i, j) of element e, with i along xi and
// j along eta, is column  e * N_B^2 + i + N_B * j.
#include <Eigen/Core>
#include <vector>

#include "geometry/topology.hpp"
#include "spectral/quadrature.hpp"

namespace vekta::geometry {

class SurfaceMesh {
 public:
  SurfaceMesh(Topology topology, int n_b);

  const Topology& topology() const { return topology_; }
  int n_elements() const { return topology_.size(); }
  int n_b() const { return n_b_; }
  int nodes_per_element() const { return n_b_ * n_b_; }
  int n_nodes() const { return n_elements() * nodes_per_element(); }
  int node(int e, int i, int j) const { return e * n_b_ * n_b_ + i + n_b_ * j; }

  const spectral::Rule1D& gll() const { return gll_; }
  /// GLL differentiation matrix, shape [N_B, N_B].
  const Eigen::MatrixXd& diff() const { return diff_; }
  /// Tensor-product GLL weights w_i w_j per node, shape [N_E N_B^2].
  const Eigen::VectorXd& parametric_weights() const { return param_w_; }
  /// Unit-sphere position of every node, shape [3, N].
  const Eigen::Matrix3Xd& unit_sphere_nodes() const { return sphere_nodes_; }

  /// Sets of coincident nodes (shared edges and corners), each of size >= 2.
  const std::vector<std::vector<int>>& coincident_groups() const { return groups_; }
  /// Index into coincident_groups() for each node, or -1 for an interior node.
  const std::vector<int>& node_group() const { return node_group_; }

  /// Replace each coincident group by its mean, column by column (dissertation eq. 3.7).
  void average_coincident(Eigen::Ref<Eigen::MatrixXd> field) const;
  /// Largest difference between two members of a coincident group, over all groups.
  double coincident_mismatch(const Eigen::Ref<const Eigen::MatrixXd>& field) const;

  /// Parametric derivatives d/dxi and d/deta of a surface field, shape [k, N].
  Eigen::MatrixXd d_xi(const Eigen::Ref<const Eigen::MatrixXd>& field) const;
  Eigen::MatrixXd d_eta(const Eigen::Ref<const Eigen::MatrixXd>& field) const;

 private:
  Topology topology_;
  int n_b_;
  spectral::Rule1D gll_;
  Eigen::MatrixXd diff_;
  Eigen::VectorXd param_w_;
  Eigen::Matrix3Xd sphere_nodes_;
  std::vector<std::vector<int>> groups_;
  std::vector<int> node_group_;
};

}  // namespace vekta::geometry
