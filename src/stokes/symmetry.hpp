#pragma once
// Mirror symmetry of a scene, used to solve the BIE on a fraction of the collocation nodes
// (docs/method.md, "Symmetry").
//
// The group G is a subgroup of the eight reflections through the coordinate planes,
// g = diag(s_x, s_y, s_z) with s = ±1. If the surface (node by node) and the linear flow are
// invariant under G, i.e. g x_n = x_{g(n)} and u∞(g x) = g u∞(x), the solution of the BIE is
// equivariant: u_{g(n)} = g u_n. Then one representative node per orbit determines the field.
//  - Simple shear u∞ = (z, 0, 0) with the cell tilted in the xz plane: G = {I, m_y, -I, C2y}
//    (the mirror y -> -y, the inversion x -> -x with u -> -u, and their product, the half turn
//    about y): a quarter of the nodes.
//  - Planar extension u∞ = (x, -y, 0) with a centred sphere or disc: all eight: an eighth.
// A node fixed by a subgroup S of G (on a mirror plane or on an axis) carries only the
// components that S leaves invariant: its value is projected by P = (1/|S|) Σ_{h ∈ S} h.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/surface_mesh.hpp"

namespace vekta::stokes {

class Symmetry {
 public:
  /// The trivial group: every node is its own representative.
  static Symmetry none(const geometry::SurfaceMesh& mesh);
  /// The largest subgroup of the coordinate-plane reflections under which the linear flow with
  /// velocity gradient `grad` and the node positions x [3, N] are invariant; node images are
  /// matched through the mesh's unit-sphere parametrisation and checked on x to `tolerance`
  /// times the largest |x|.
  static Symmetry detect(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x,
                         const Eigen::Matrix3d& grad, double tolerance = 1e-9);
  /// The subgroup of `full` whose reflections are all listed in `allowed` (sign vectors); for
  /// tests and for scenes that restrict the reduction.
  static Symmetry restricted(const Symmetry& full, const std::vector<Eigen::Vector3d>& allowed);

  int order() const { return static_cast<int>(elements_.size()); }
  bool trivial() const { return order() <= 1; }
  /// The group's reflections as sign vectors (s_x, s_y, s_z); the identity first.
  const std::vector<Eigen::Vector3d>& elements() const { return elements_; }
  /// A short name: "none", or the generators, e.g. "m_y, inversion" (shear), "m_x, m_y, m_z".
  std::string name() const;

  int n_nodes() const { return static_cast<int>(rep_of_.size()); }
  /// Node index of each representative, ascending; the reduced fields are [k, n_representatives].
  const std::vector<int>& representatives() const { return reps_; }
  int n_representatives() const { return static_cast<int>(reps_.size()); }
  /// For each node n: the index r of its orbit's representative and the factor c_n [3] with
  /// u_n = c_n ∘ v_r (componentwise) for the reduced value v_r: c_n = g P_r for any g with
  /// g(rep) = n, P_r the projection of the representative's stabiliser.
  const std::vector<int>& representative_of() const { return rep_of_; }
  const Eigen::Matrix3Xd& factors() const { return factor_; }
  /// The node g(n) for the group element with index g (into elements()).
  int image(int g, int n) const { return images_[static_cast<size_t>(g)][static_cast<size_t>(n)]; }

  /// full [3, N] from reduced [3, R]: full_n = c_n ∘ reduced_{r(n)}.
  void expand(const Eigen::Ref<const Eigen::Matrix3Xd>& reduced,
              Eigen::Ref<Eigen::Matrix3Xd> full) const;
  /// reduced [3, R]: the values at the representatives, projected onto their stabilisers.
  void restrict_to(const Eigen::Ref<const Eigen::Matrix3Xd>& full,
                   Eigen::Ref<Eigen::Matrix3Xd> reduced) const;
  /// The largest |full_n - c_n ∘ full_{rep(n)}| over all nodes: 0 for an invariant field.
  double asymmetry(const Eigen::Ref<const Eigen::Matrix3Xd>& full) const;
  /// Whether the linear flow U + grad·x is invariant (U_i = 0 where s_i = -1, grad_ij = 0 where
  /// s_i != s_j, for every element).
  bool admits_flow(const Eigen::Vector3d& U, const Eigen::Matrix3d& grad) const;

 private:
  /// Orbits, representatives and factors of the group `signs` acting on n nodes through
  /// `images` ([g][n]: the node g(n)); signs[0] is the identity.
  static Symmetry build(int n, std::vector<Eigen::Vector3d> signs,
                        std::vector<std::vector<int>> images);

  std::vector<Eigen::Vector3d> elements_;
  std::vector<std::vector<int>> images_;  // [g][n]: the node g(n)
  std::vector<int> reps_, rep_of_;
  Eigen::Matrix3Xd factor_;
};

}  // namespace vekta::stokes
