#pragma once
// First-order smoothing of the geometry and of the membrane load across element edges
// (dissertation §3.3, eqs. 3.7-3.13).
#include <Eigen/Core>

#include "geometry/surface_mesh.hpp"
#include "mechanics/hermite.hpp"
#include "mechanics/reference_geometry.hpp"

namespace vekta::mechanics {

class Smoother {
 public:
  /// Precomputes the 1-D Hermite-like operator (eq. 3.10) for the mesh's N_B (>= 4); keeps a
  /// copy of the mesh.
  explicit Smoother(const geometry::SurfaceMesh& mesh);

  /// Eqs. 3.7-3.11: average coincident positions; average A = t_a ⊗ T^a over coincident nodes;
  /// edge tangents (t_a)_new = A_new T_a; Hermite-like pass along ξ on every η-line, then along
  /// η on every ξ-line. `x`: node positions, shape [3, N], smoothed in place.
  /// Measured limitation (tests/mechanics/test_smoothing.cpp): positions and corner normals
  /// become continuous to round-off, but along edges that are ξ-edges of an element the
  /// η-pass re-interpolates the imposed ∂x/∂ξ with the corner twist ∂_ξ(∂x/∂η)_new, which is
  /// incompatible with ∂_η(∂x/∂ξ)_new unless the averaged A is a gradient; an O(mismatch)
  /// normal jump remains there (the passes are exact for compatible data).
  void smooth_geometry(const ReferenceGeometry& ref, Eigen::Matrix3Xd& x) const;

  /// Eqs. 3.12-3.13 on the load Δf (shape [3, N], in place) of the surface `x` (shape [3, N]):
  /// average coincident values; average ∇s Δf = t^a ⊗ ∂_a Δf; (∂_b Δf)_new = t_b·(∇s Δf)_new;
  /// the same two Hermite-like passes.
  void smooth_load(const Eigen::Matrix3Xd& x, Eigen::Matrix3Xd& load) const;

  /// The two passes alone: f (shape [k, N]) is replaced, line by line, by the polynomials of
  /// eq. 3.10 whose endpoint derivatives are df_dxi at the ξ = ±1 edges (ξ-pass, every η-line)
  /// and df_deta at the η = ±1 edges (η-pass, every ξ-line). Interior columns of df_* are unused.
  void hermite_passes(Eigen::MatrixXd& f, const Eigen::MatrixXd& df_dxi,
                      const Eigen::MatrixXd& df_deta) const;

  const HermiteLine& line() const { return line_; }

 private:
  void xi_pass(Eigen::MatrixXd& f, const Eigen::MatrixXd& df_dxi) const;
  void eta_pass(Eigen::MatrixXd& f, const Eigen::MatrixXd& df_deta) const;

  geometry::SurfaceMesh mesh_;
  HermiteLine line_;
};

/// Largest coincident-node difference of the strain tensor A = t_a ⊗ T^a (max abs entry): the
/// first-order mismatch that eqs. 3.8-3.11 remove. `x`: shape [3, N].
double strain_mismatch(const geometry::SurfaceMesh& mesh, const ReferenceGeometry& ref,
                       const Eigen::Matrix3Xd& x);
/// Largest coincident-node difference of the unit normal n (max abs component).
double normal_mismatch(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x);
/// Largest coincident-node difference of ∇s f = t^a ⊗ ∂_a f, for f of shape [3, N] on x.
double gradient_mismatch(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x,
                         const Eigen::Matrix3Xd& f);

}  // namespace vekta::mechanics
