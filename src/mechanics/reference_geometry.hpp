#pragma once
// The elastic reference shape's tangent bases, computed once (dissertation §2.2: capital
// letters denote the reference, T_a and T^a).
#include <Eigen/Core>
#include <vector>

#include "geometry/surface_geometry.hpp"
#include "geometry/surface_mesh.hpp"

namespace vekta::mechanics {

/// The node director of a C0 surface: at each node the mean of its copies' unit normals,
/// normalised (the copy's own normal at an interior node), shared by every copy, and its
/// parametric derivatives within each element. The bending energy measures curvature as
/// H = ½ t^a·∂_a ñ (½ ∇s·ñ: 1/R on a sphere, geometry/surface_geometry.hpp's sign) rather than
/// from x_{,ab}: its edge terms then act on the rotation of the shared director, the same for the
/// elements on both sides, and cancel to the jump of the bending moment across the edge, where
/// the second derivatives of x would leave each element's edge moment on its own nodes
/// (membrane.cpp, add_bending_force).
struct Director {
  Eigen::Matrix3Xd n;       // ñ of every copy, shape [3, N]
  Eigen::VectorXd length;   // |Σ n_c| over the node's copies (1 at an interior node), shape [N]
  Eigen::Matrix3Xd d1, d2;  // ∂ñ/∂ξ, ∂ñ/∂η within each element, shape [3, N]
};
Director node_director(const geometry::SurfaceMesh& mesh, const geometry::SurfaceGeometry& g);
/// ½ t^a·∂_a ñ of copy c.
double director_mean_curvature(const geometry::SurfaceGeometry& g, const Director& d,
                               Eigen::Index c);

/// Mean node position of every element of `x` (shape [3, N]), shape [3, n_elements].
Eigen::Matrix3Xd element_centroids(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x);

/// The signed fold ψ_ab = (n_a - n_b)·u_ab of a pair of copies a, b of an edge node, u_ab =
/// (c_a - c_b)/|c_a - c_b| the unit vector between the centroids of their elements. Along an
/// edge the jump n_a - n_b lies across it, so ψ = ±2 sin(θ/2) cos β for a fold angle θ (β: the
/// angle between u and the edge's normal in the surface, the elements' skew); it is positive
/// where the surface is convex across the edge, and a smooth, rigid-motion-invariant function
/// of x. `n`: unit normals of the copies [3, N]; `centroid`: element_centroids; `per`: nodes per
/// element.
struct Fold {
  double psi;
  Eigen::Vector3d jump, u;  // n_a - n_b and u_ab
  double separation;        // |c_a - c_b|
};
Fold signed_fold(const Eigen::Matrix3Xd& n, const Eigen::Matrix3Xd& centroid, int per, int a,
                 int b);

/// One pair (a, b), a < b in a coincident group, of copies of an edge node: its weight
/// ½(ℓ_a + ℓ_b) in the discrete edge integral of the hinge penalty (membrane.hpp) and the
/// reference shape's signed fold Ψ_ab across the edge.
struct HingePair {
  int a, b;
  double weight, rest_fold;
};

class ReferenceGeometry {
 public:
  /// x_ref: reference node positions, shape [3, N] in the layout of `mesh`.
  ReferenceGeometry(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x_ref);

  const Eigen::Matrix3Xd& positions() const { return x_ref_; }  // shape [3, N]
  const Eigen::Matrix3Xd& T1() const { return T1_; }            // T_1 = dX/dξ, shape [3, N]
  const Eigen::Matrix3Xd& T2() const { return T2_; }            // T_2 = dX/dη, shape [3, N]
  const Eigen::Matrix3Xd& T1_contra() const { return Tc1_; }    // T^1, shape [3, N]
  const Eigen::Matrix3Xd& T2_contra() const { return Tc2_; }    // T^2, shape [3, N]
  /// Every pair of copies of every edge node with its weight and its reference fold, in the
  /// order of the mesh's coincident groups: the hinge penalty's terms, fixed by the reference.
  /// ℓ_c is the reference length that copy c carries along its element edge (1-D GLL weight
  /// times |dX/ds|, half of each direction at a corner); Ψ uses the reference normals N.
  const std::vector<HingePair>& hinge_pairs() const { return hinge_pairs_; }
  /// The reference shape's mean curvature H_R of every copy, ½ t^a·∂_a ñ of its node director,
  /// shape [N]: the curvature the bending energy is measured from (membrane.hpp, Bending).
  const Eigen::VectorXd& mean_curvature() const { return H_; }

 private:
  Eigen::Matrix3Xd x_ref_, T1_, T2_, Tc1_, Tc2_;
  Eigen::VectorXd H_;
  std::vector<HingePair> hinge_pairs_;
};

}  // namespace vekta::mechanics
