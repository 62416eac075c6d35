#pragma once
// The elastic reference shape's tangent bases, computed once (dissertation §2.2: capital
// letters denote the reference, T_a and T^a).
#include <Eigen/Core>

#include "geometry/surface_mesh.hpp"

namespace vekta::mechanics {

class ReferenceGeometry {
 public:
  /// x_ref: reference node positions, shape [3, N] in the layout of `mesh`.
  ReferenceGeometry(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x_ref);

  const Eigen::Matrix3Xd& positions() const { return x_ref_; }   // shape [3, N]
  const Eigen::Matrix3Xd& T1() const { return T1_; }             // T_1 = dX/dξ, shape [3, N]
  const Eigen::Matrix3Xd& T2() const { return T2_; }             // T_2 = dX/dη, shape [3, N]
  const Eigen::Matrix3Xd& T1_contra() const { return Tc1_; }     // T^1, shape [3, N]
  const Eigen::Matrix3Xd& T2_contra() const { return Tc2_; }     // T^2, shape [3, N]
  /// The reference length ℓ_c that copy c of an edge node carries along its element edge (1-D
  /// GLL weight times |dX/ds|, half of each direction at a corner; 0 for interior nodes): the
  /// edge measure of the hinge penalty (membrane.hpp). Shape [N].
  const Eigen::VectorXd& edge_lengths() const { return edge_length_; }
  /// Outward unit normal N of each copy (its element's), shape [3, N]: the reference of the
  /// hinge penalty's normal jumps (membrane.hpp).
  const Eigen::Matrix3Xd& normals() const { return N_; }
  /// Mean node position of each element, shape [3, n_elements]: the reference of the hinge
  /// penalty's signed folds (membrane.cpp).
  const Eigen::Matrix3Xd& element_centroids() const { return centroid_; }

 private:
  Eigen::Matrix3Xd x_ref_, T1_, T2_, Tc1_, Tc2_, N_, centroid_;
  Eigen::VectorXd edge_length_;
};

}  // namespace vekta::mechanics
