#include "stokes/bie_solver.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geometry/surface_geometry.hpp"
#include "stokes/gmres.hpp"

namespace vekta::stokes {

BoundaryIntegralSolver::BoundaryIntegralSolver(const geometry::SurfaceMesh& mesh, BieOptions options)
    : mesh_(&mesh), tables_(mesh, options) {}

NearField BoundaryIntegralSolver::near_field(const Eigen::Matrix3Xd& x) const {
  if (x.cols() != mesh_->n_nodes())
    throw std::invalid_argument("BoundaryIntegralSolver: fields must have one column per node");
  return LayerPotentials(tables_, x, false).near_field();
}

BieResult BoundaryIntegralSolver::solve(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& load,
                                        const LinearFlow& flow, double lambda,
                                        double capillary_number, const Eigen::Matrix3Xd* guess,
                                        const NearField* near) const {
  if (!(lambda > 0)) throw std::invalid_argument("BoundaryIntegralSolver: lambda must be > 0");
  if (!(capillary_number > 0)) throw std::invalid_argument("BoundaryIntegralSolver: Ca must be > 0");
  const Eigen::Index n = mesh_->n_nodes();
  if (x.cols() != n || load.cols() != n || (guess && guess->cols() != n))
    throw std::invalid_argument("BoundaryIntegralSolver: fields must have one column per node");
  constexpr double pi = std::numbers::pi;
  const LayerPotentials layers(tables_, x, lambda != 1.0, near);
  // rhs = 2 u∞ - (1/(4π Ca)) ∮ S·Δf dS
  Eigen::Matrix3Xd rhs = 2.0 * flow.at(x);
  if (!load.isZero(0.0)) rhs -= layers.single_layer(load) / (4.0 * pi * capillary_number);

  BieResult result;
  if (lambda == 1.0) {
    result.u = 0.5 * rhs;
  } else {
    // (1+λ) u - ((1-λ)/(4π)) PV∮ u·T·n dS = rhs
    // Wielandt deflation [Pozrikidis1992 §4.7]: with K = (1/4π) PV∮ ·T·n dS, the flux
    // functional ⟨n, u⟩ = ∮ u·n dS is a left eigenvector of K with eigenvalue 1, so the
    // operator has the eigenvalue 2λ (singular as λ → 0), which slows GMRES at λ < 1. With
    // K' = K − v ⟨n, ·⟩ / ⟨n, v⟩ (v the node normals) that eigenvalue becomes 1 + λ and the rest
    // of the spectrum is unchanged. The exact solution has zero flux (incompressible interior),
    // so it solves both forms; the discrete flux error is divided by 1 + λ instead of 2λ.
    const double a = 1.0 + lambda, b = (1.0 - lambda) / (4.0 * pi);
    Eigen::Matrix3Xd v;
    double v_flux = 0.0;
    if (tables_.options().deflate_flux) {
      v = geometry::compute_first_order_geometry(*mesh_, x).n;
      v_flux = layers.normal_flux(v);
    }
    const LinearOperator op = [&](const Eigen::VectorXd& w, Eigen::VectorXd& y) {
      const Eigen::Map<const Eigen::Matrix3Xd> u(w.data(), 3, n);
      Eigen::Map<Eigen::Matrix3Xd> out(y.data(), 3, n);
      out = a * u - b * layers.double_layer(u);
      if (v_flux != 0.0) out += ((1.0 - lambda) * layers.normal_flux(u) / v_flux) * v;
    };
    Eigen::VectorXd sol = guess ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(guess->data(), 3 * n))
                                : Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(flow.at(x).data(), 3 * n));
    const GmresReport rep = gmres(op, Eigen::Map<const Eigen::VectorXd>(rhs.data(), 3 * n), sol,
                                  tables_.options().gmres_tolerance, tables_.options().gmres_restart,
                                  tables_.options().gmres_max_iterations);
    result.u = Eigen::Map<const Eigen::Matrix3Xd>(sol.data(), 3, n);
    result.iterations = rep.iterations;
    result.residual = rep.residual;
    result.converged = rep.converged;
  }
  mesh_->average_coincident(result.u);
  return result;
}

}  // namespace vekta::stokes
