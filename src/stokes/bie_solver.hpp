#pragma once
// The boundary integral equation of a drop or capsule with viscosity ratio λ in an unbounded
// linear flow, nondimensional (numerics.md §4, dissertation eq. 1.4):
//   (1+λ) u(x0) - 2 u∞(x0) = -(1/(4π Ca)) ∮ S·Δf dS + ((1-λ)/(4π)) PV∮ u·T·n dS.
//
// Collocation: at the GLL basis nodes themselves. Every node copy (a node on an element edge
// or corner appears once per element holding it) is an unknown and a collocation point; the
// copies are averaged at the end (dissertation eq. 3.7). Chosen over the dissertation's
// Gauss-Legendre collocation because it needs no GL -> GLL recovery step and no extra
// interpolation error at element corners, and every element holding an edge node integrates
// it with its own Duffy rule about that node (degenerate triangles dropped), so edge nodes
// are no harder than interior ones. The identity tests in tests/stokes verify it.
#include <Eigen/Core>

#include "geometry/surface_mesh.hpp"
#include "stokes/layer_potentials.hpp"
#include "stokes/options.hpp"

namespace vekta::stokes {

/// u∞(x) = U + grad · x.
struct LinearFlow {
  Eigen::Vector3d U = Eigen::Vector3d::Zero();
  Eigen::Matrix3d grad = Eigen::Matrix3d::Zero();
  /// u∞ at every column of x, shape [3, N].
  Eigen::Matrix3Xd at(const Eigen::Matrix3Xd& x) const { return (grad * x).colwise() + U; }
};

struct BieResult {
  Eigen::Matrix3Xd u;       // interface velocity at the nodes, shape [3, N]
  int iterations = 0;       // GMRES operator applications (0 for λ = 1)
  double residual = 0;      // final relative residual
  bool converged = true;
};

class BoundaryIntegralSolver {
 public:
  BoundaryIntegralSolver(const geometry::SurfaceMesh& mesh, BieOptions options = {});

  /// x: node positions [3, N]; load: Δf at the nodes [3, N] (traction scaled by G_s/l);
  /// guess: a previous u [3, N] to start GMRES from, or null (then u∞ is used); near: the
  /// near field to integrate with (near_field() of a nearby geometry), or null for x's own.
  BieResult solve(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& load, const LinearFlow& flow,
                  double lambda, double capillary_number, const Eigen::Matrix3Xd* guess,
                  const NearField* near = nullptr) const;

  /// The near-field classification of geometry x [3, N] (stokes/layer_potentials.hpp).
  NearField near_field(const Eigen::Matrix3Xd& x) const;

  const QuadratureTables& tables() const { return tables_; }

 private:
  const geometry::SurfaceMesh* mesh_;
  QuadratureTables tables_;
};

}  // namespace vekta::stokes
