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

 private:
  Eigen::Matrix3Xd x_ref_, T1_, T2_, Tc1_, Tc2_;
};

}  // namespace vekta::mechanics
