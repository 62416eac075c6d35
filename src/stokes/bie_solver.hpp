#pragma once
// The boundary integral equation of a drop or capsule with viscosity ratio λ in an unbounded
// linear flow, nondimensional (docs/method.md, "Boundary integral equation"; dissertation eq. 1.4):
//   (1+λ) u(x0) - 2 u∞(x0) = -(1/(4π Ca)) ∮ S·Δf dS + ((1-λ)/(4π)) PV∮ u·T·n dS.
//
// Collocation: at the GLL basis nodes themselves. Every node copy (a node on an element edge
// or corner appears once per element holding it) is an unknown and a collocation point; the
// copies are averaged at the end (dissertation eq. 3.7). Chosen over the dissertation's
// Gauss-Legendre collocation because it needs no GL -> GLL recovery step and no extra
// interpolation error at element corners, and every element holding an edge node integrates
// it with its own Duffy rule about that node (degenerate triangles dropped), so edge nodes
// are no harder than interior ones. The identity tests in tests/stokes verify it.
//
// With a Symmetry, only its representatives are collocated and unknown; the rest follow by
// u_{g(n)} = g u_n. For λ ≠ 1 the equation is solved by GMRES, right-preconditioned by the LU
// factors of the operator assembled (as a dense matrix, the same quadrature) at an earlier
// geometry: exact at that geometry, it ages as the nodes move with the membrane and is
// refactored once a solve needs more than BieOptions::preconditioner_refresh iterations.
#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <stdexcept>

#include "geometry/surface_mesh.hpp"
#include "stokes/gmres.hpp"
#include "stokes/layer_potentials.hpp"
#include "stokes/options.hpp"
#include "stokes/symmetry.hpp"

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
  int iterations = 0;       // GMRES iterations (0 for λ = 1)
  int applications = 0;     // double-layer applications, iterations included
  bool refactored = false;  // the preconditioner was refactored for this solve
  double residual = 0;      // final relative residual
  bool converged = true;
};

/// A solution and the response to a second load on the same geometry (solve_with_response).
struct BiePair {
  BieResult u, du;
};

/// Running totals of a solver's work, for benchmarks and run statistics.
struct BieCounters {
  long solves = 0, iterations = 0, applications = 0, factorisations = 0;
  /// Solves by GMRES iteration count (the last bin: that many or more), λ ≠ 1 solves only.
  std::array<long, 64> histogram{};
  /// The q-quantile (0..1) of the iterations per λ ≠ 1 solve, from the histogram; 0 if none.
  int iteration_quantile(double q) const;
  /// The counts since `start` (an earlier copy).
  BieCounters since(const BieCounters& start) const;
};

/// A symmetric solve given a shape or load that has lost the solver's symmetry beyond round-off
/// (a symmetry-breaking mode has grown, or a near-singular state amplifies the round-off): a
/// property of the run's state, which the dynamics reports as a numerical failure.
class SymmetryBroken : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class BoundaryIntegralSolver {
 public:
  /// symmetry: the scene's mirror symmetry (Symmetry::detect), or none.
  BoundaryIntegralSolver(const geometry::SurfaceMesh& mesh, BieOptions options = {},
                         const Symmetry* symmetry = nullptr);
  BoundaryIntegralSolver(const BoundaryIntegralSolver&) = delete;
  BoundaryIntegralSolver& operator=(const BoundaryIntegralSolver&) = delete;

  /// x: node positions [3, N]; load: Δf at the nodes [3, N] (traction scaled by G_s/l);
  /// guess: a previous u [3, N] to start plain GMRES from, or null (then u∞ is used; the LU-
  /// preconditioned GMRES starts from zero); near: the
  /// near field to integrate with (near_field() of a nearby geometry), or null for x's own.
  /// With a symmetry, x, the load and the flow must be invariant (std::invalid_argument).
  BieResult solve(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& load, const LinearFlow& flow,
                  double lambda, double capillary_number, const Eigen::Matrix3Xd* guess,
                  const NearField* near = nullptr);

  /// The solution for `load` and the response du to `dload` alone (no flow), on the same
  /// geometry, operator and near field: by linearity the solution for load + s dload is
  /// u + s du. dguess warm-starts du. Used for the area constraint (dynamics/capsule_model.hpp).
  /// With BieOptions::response = fused (the default) the two solves run together: their single
  /// layers as one pair, their GMRES runs in step with each double-layer application paired
  /// (solve_prepared_pair); each solve's arithmetic is its sequential one but for the LU refresh,
  /// which the pair decides once.
  /// `dload_scale` is the magnitude dload's round-off is relative to: for a difference quotient
  /// (f(α + h) − f(α)) / h it is 2 max|f| / h, since each of the two loads may carry the
  /// asymmetry a single load is allowed; 0 judges dload against its own magnitude.
  BiePair solve_with_response(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& load,
                              const Eigen::Matrix3Xd& dload, const LinearFlow& flow, double lambda,
                              double capillary_number, const Eigen::Matrix3Xd* guess,
                              const Eigen::Matrix3Xd* dguess, const NearField* near = nullptr,
                              double dload_scale = 0.0);

  /// The near-field classification of geometry x [3, N] at the solver's targets.
  NearField near_field(const Eigen::Matrix3Xd& x);
  /// Forget the preconditioner: the next λ ≠ 1 solve refactors.
  void reset_preconditioner() { factored_ = false; }

  const QuadratureTables& tables() const { return tables_; }
  const Symmetry& symmetry() const { return symmetry_; }
  const BieCounters& counters() const { return counters_; }

 private:
  /// Assemble (1+λ) I - b D + the deflation term at the current geometry and factor it.
  void factor(double lambda, const Eigen::Matrix3Xd& v_targets, double v_flux);
  /// With a symmetry: x invariant to 1e-8 of its size, the load to 1e-6 of max(max|load|,
  /// load_scale, 1) (SymmetryBroken otherwise).
  void check(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& load, const LinearFlow& flow,
             double lambda, double capillary_number, const Eigen::Matrix3Xd* guess,
             double load_scale = 0.0) const;
  /// Geometry of a solve: layer potentials at x and the deflation vector.
  void prepare(const Eigen::Matrix3Xd& x, double lambda, const NearField* near);
  /// rhs_ = 2 u∞ (if flow) - S[load] / (4π Ca) at the targets.
  void right_hand_side(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& load,
                       const LinearFlow* flow, double capillary_number);
  /// right_hand_side for load (with the flow) into rhs_ and for dload (without) into rhs2_,
  /// the two single layers as one pair.
  void right_hand_side_pair(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& load,
                            const Eigen::Matrix3Xd& dload, const LinearFlow& flow,
                            double capillary_number);
  /// Solve for rhs_ on the prepared geometry; the start is guess, or u∞ (flow), or rhs/(1+λ).
  BieResult solve_prepared(const Eigen::Matrix3Xd& x, const LinearFlow* flow, double lambda,
                           const Eigen::Matrix3Xd* guess);
  /// solve_prepared for rhs_ (flow, guess) and rhs2_ (no flow, dguess), the two GMRES runs in
  /// step with their operator applications paired.
  BiePair solve_prepared_pair(const Eigen::Matrix3Xd& x, const LinearFlow* flow, double lambda,
                              const Eigen::Matrix3Xd* guess, const Eigen::Matrix3Xd* dguess);
  /// y = the operator at the reduced unknowns w [3T], given the double layer of expand(w) and
  /// its flux ∮ expand(w)·n dS (LayerPotentials::density_flux).
  void operator_values(const Eigen::VectorXd& w, const Eigen::Matrix3Xd& layer, double flux,
                       double lambda, Eigen::VectorXd& y) const;
  /// full [3, N] = the nodal field of the reduced unknowns w [3T] (the symmetry's images).
  void expand_reduced(const Eigen::VectorXd& w, Eigen::Matrix3Xd& full) const;
  /// rhs [3, T] = 2 u∞ at the targets, or 0 without a flow.
  void flow_term(const Eigen::Matrix3Xd& x, const LinearFlow* flow, Eigen::Matrix3Xd& rhs) const;
  /// The load the solve integrates: itself, or with a symmetry its invariant part, in full.
  const Eigen::Matrix3Xd& invariant_load(const Eigen::Matrix3Xd& load, Eigen::Matrix3Xd& full);
  /// The right preconditioner for GMRES: the LU factors, or null for plain GMRES.
  const VectorMap* preconditioner() const {
    return tables_.options().preconditioner == Preconditioner::lu ? &lu_map_ : nullptr;
  }
  /// Refactor the LU preconditioner if it is missing, of another λ, or has aged.
  void refresh_preconditioner(double lambda, BieResult& result);
  /// The GMRES start for right-hand side rhs (see solve_prepared) into start.
  void start_value(const Eigen::Matrix3Xd& x, const LinearFlow* flow, double lambda,
                   const Eigen::Matrix3Xd* guess, const Eigen::Matrix3Xd& rhs,
                   Eigen::VectorXd& start);
  /// The GMRES report into result and the iteration histogram.
  void record(const GmresReport& rep, BieResult& result);
  /// result.u = the averaged nodal field of the reduced solution sol; the solve counters.
  void finish(const Eigen::Matrix3Xd& sol, BieResult& result);

  const geometry::SurfaceMesh* mesh_;
  QuadratureTables tables_;
  Symmetry symmetry_;
  LayerPotentials layers_;         // holds a pointer to symmetry_
  GmresWorkspace gmres_, gmres2_;  // the second: the response solve of a fused pair
  // Scratch of a solve, [3, T] (targets) and [3, N] (nodes); the 2s: the fused pair's response.
  Eigen::Matrix3Xd rhs_, sol_, v_targets_, flux_w_, u_full_, out_t_, load_t_, load_full_;
  Eigen::Matrix3Xd rhs2_, u_full2_, out_t2_, load_full2_;
  // The GMRES unknowns and right-hand sides, [3T].
  Eigen::VectorXd gmres_x_, rhs_vector_, gmres_x2_, rhs_vector2_;
  double v_flux_ = 0.0;    // ⟨n, v⟩ of the deflation vector (0: no deflation)
  Eigen::MatrixXd dense_;  // the assembled operator before factoring, [3T, 3T]
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  /// z = lu_⁻¹ r, and the map GMRES calls it through (the solver is neither copied nor moved).
  struct LuSolve {
    const Eigen::PartialPivLU<Eigen::MatrixXd>* lu;
    void operator()(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
      z.noalias() = lu->solve(r);
    }
  };
  LuSolve lu_solve_{&lu_};
  VectorMap lu_map_{lu_solve_};
  bool factored_ = false;
  double factored_lambda_ = 0.0;
  int last_iterations_ = 0;
  BieCounters counters_;
};

}  // namespace vekta::stokes
