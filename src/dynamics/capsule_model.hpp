#pragma once
// The right-hand side of dx/dt = u: membrane load from the shape, then the Stokes BIE.
// One evaluation reads as the method: compute_tensions(); smooth_load(); solve_bie().
#include <Eigen/Core>
#include <memory>

#include "dynamics/flows.hpp"
#include "geometry/surface_mesh.hpp"
#include "geometry/surface_quadrature.hpp"
#include "mechanics/membrane.hpp"
#include "stokes/bie_solver.hpp"
#include "stokes/symmetry.hpp"

namespace vekta::dynamics {

struct ModelParameters {
  mechanics::MembraneLaw law;
  double viscosity_ratio;
  Eigen::Matrix3d flow_gradient;
  CaSchedule capillary_number;
  bool smoothing =
      false;  // the dissertation's smoothing (docs/method.md §3): off, as the scene's default
  stokes::BieOptions bie;
  mechanics::HingePenalty
      hinge_penalty;  // C0 interior penalty on normal jumps at edges (mechanics/membrane.hpp)
  /// Remove the net normal flux Q = ∮ u·n dS from the solved velocity, u -= (Q/A) n (the exact
  /// velocity of an incompressible interior has Q = 0; the discrete one has its quadrature error).
  bool volume_correction = false;
  /// The mirror symmetry the BIE is reduced by (none: the full solve).
  stokes::Symmetry symmetry;
  mechanics::Bending bending;  // bending resistance from the reference curvature (membrane.hpp)
  mechanics::PrestressForm prestress_form = mechanics::PrestressForm::stretch;  // how α enters
  /// Impose the flow about the cell's centroid (scene [flow] follow_centroid; full solves only).
  bool follow_centroid = false;
};

/// The area constraint of adaptive prestress: α is chosen at every evaluation so that the
/// area rate is dA/dt = -(A - A0)/τ (evaluate_constrained).
struct AreaConstraint {
  double area0 = 0.0;            // the reference area, by the GL rule of M = 2 N_B points
  double relaxation_time = 0.1;  // τ
};

class CapsuleModel {
 public:
  CapsuleModel(const geometry::SurfaceMesh& mesh, const Eigen::Matrix3Xd& x_ref,
               ModelParameters params);

  struct Evaluation {
    Eigen::Matrix3Xd u;                 // interface velocity, shape [3, N]
    Eigen::Matrix3Xd du;                // constrained: the velocity per unit α, [3, N]
    double alpha = 0.0;                 // the prestress u belongs to
    mechanics::MembraneState membrane;  // load and tensions at the nodes (at the α passed in)
    stokes::BieResult bie;              // solver report (u is moved out)
    int iterations = 0;                 // GMRES iterations of the evaluation's solves
  };
  /// The interface velocity for shape x at time t with prestress alpha; `guess` warm-starts
  /// GMRES; `near` is the BIE near field to use (near_field() of the step's start shape), or
  /// null for x's own. Throws NumericalError if GMRES does not converge.
  Evaluation evaluate(double t, const Eigen::Matrix3Xd& x, double alpha,
                      const Eigen::Matrix3Xd* guess, const stokes::NearField* near = nullptr);
  /// The velocity for shape x at time t under the area constraint: with the load linearised
  /// about alpha_guess, f(α) = f(α_g) + (α - α_g) ∂f/∂α (the BIE is linear in the load), u(α) =
  /// u0 + (α - α_g) u1 and α solves Ȧ(u(α)) = -(A(x) - A0)/τ. dguess warm-starts u1.
  Evaluation evaluate_constrained(double t, const Eigen::Matrix3Xd& x, double alpha_guess,
                                  const AreaConstraint& constraint, const Eigen::Matrix3Xd* guess,
                                  const Eigen::Matrix3Xd* dguess,
                                  const stokes::NearField* near = nullptr);
  /// The area of x and its rate for velocity v: Σ_q w_q |x_ξ × x_η| and its derivative along v,
  /// on the Gauss-Legendre rule of M = 2 N_B points (the area the monitor measures).
  double area(const Eigen::Matrix3Xd& x) const;
  double area_rate(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v) const;
  const stokes::BieCounters& solver_counters() const { return bie_.counters(); }
  /// Forget the BIE preconditioner (a checkpoint: a resumed run starts from the same state).
  void reset_preconditioner() { bie_.reset_preconditioner(); }

  /// The BIE near field of shape x, for the stages of a step that starts at x.
  stokes::NearField near_field(const Eigen::Matrix3Xd& x) { return bie_.near_field(x); }
  /// Geometry smoothing after a step from x_old to x (dissertation eqs. 3.7-3.11), applied
  /// to the step's increment: x = x_old + S(x - x_old). S is linear in x (positions,
  /// tangents A·T_a and the Hermite interpolation all are), so this equals the dissertation's
  /// S(x) whenever x_old is already smooth (S x_old = x_old). It is not for a spectral shape:
  /// the interpolated sphere at N_B = 6 has S x - x ~ 2e-6 at every application (5e-11 at
  /// N_B = 12; measured, docs/validation.md), which smoothing the whole shape adds every step,
  /// an error that grows like 1/Δt. No-op when smoothing is off.
  void smooth_geometry(const Eigen::Matrix3Xd& x_old, Eigen::Matrix3Xd& x) const;

  const geometry::SurfaceMesh& mesh() const { return mesh_; }
  const ModelParameters& parameters() const { return params_; }
  const mechanics::ReferenceGeometry& reference() const { return ref_; }
  /// The membrane state of shape x at prestress alpha under this model's law, hinge penalty and
  /// bending: the load evaluate() solves with, and the tensions the records report.
  mechanics::MembraneState membrane_state(const Eigen::Matrix3Xd& x, double alpha) const;

 private:
  /// (x_ξ × x_η) w_q at the Gauss-Legendre points (M = 2 N_B, the volume's rule),
  /// shape [3, N_E M²].
  Eigen::Matrix3Xd quadrature_area_normal(const Eigen::Matrix3Xd& x) const;
  /// The imposed linear flow, about the centroid of `x` if params.follow_centroid.
  stokes::LinearFlow imposed_flow(const Eigen::Matrix3Xd& x) const;
  /// ∮ v·n dS over the interpolated surface, given its quadrature_area_normal.
  double normal_flux(const Eigen::Matrix3Xd& area_normal, const Eigen::MatrixXd& v) const;
  /// u -= (Q(u)/Q(n)) n: the velocity's net normal flux removed (volume_correction).
  void remove_normal_flux(const Eigen::Matrix3Xd& x, const mechanics::MembraneState& m,
                          Eigen::Matrix3Xd& u) const;
  void throw_if_unconverged(double t, const stokes::BieResult& r) const;
  /// The solver's SymmetryBroken as the run's numerical failure at time t (exit 3).
  [[noreturn]] void throw_symmetry_broken(double t, const stokes::SymmetryBroken& e) const;

  const geometry::SurfaceMesh& mesh_;
  ModelParameters params_;
  mechanics::ReferenceGeometry ref_;
  mechanics::Smoother smoother_;
  geometry::SurfaceQuadrature quad_;
  stokes::BoundaryIntegralSolver bie_;
};

}  // namespace vekta::dynamics
