#pragma once
// Quadrature and solver parameters of the boundary integral solver. The defaults are the
// ones the tests in tests/stokes were run with (see docs/performance.md for accuracy vs cost).

namespace vekta::stokes {

/// The largest N_B the layer potentials take: their per-line interpolation buffers are fixed at
/// this size (layer_potentials.cpp). Scenes and bench settings check against it.
inline constexpr int kMaxPoints = 16;

/// Right preconditioner of the λ ≠ 1 solve (bie_solver.hpp).
enum class Preconditioner {
  none,  // plain GMRES
  lu,    // LU factors of the assembled operator of an earlier geometry, refreshed on demand
};

/// How BoundaryIntegralSolver::solve_with_response runs its two solves (the area constraint's
/// load and response, on one operator).
enum class ResponseSolve {
  fused,       // together: the single layers as a pair, the GMRES runs in step with paired
               // double-layer applications (each solve's arithmetic unchanged)
  sequential,  // one solve after the other
};

struct BieOptions {
  /// Gauss-Legendre points per direction per element for regular (far) integration;
  /// 0 means N_B of the mesh.
  int far_order = 0;
  /// Duffy rule about the self / nearest node (duffy_rule.hpp). 0, 0: the default rule, sized
  /// per triangle for the mesh's N_B (sized_duffy_rule). Both > 0: the fixed rule of
  /// singular_radial GL points along the ray and singular_angular per piece of each triangle
  /// side, graded by singular_grading (10 x 6, g = 2 reproduces the runs of docs/ made before the
  /// sized rule).
  int singular_radial = 0, singular_angular = 0;
  /// Radial grading exponent g of the fixed Duffy rule (σ = s^g): 2 resolves neighbours across an
  /// edge.
  double singular_grading = 2.0;
  /// An element whose nearest node lies within near_distance * sqrt(element area) of the target
  /// is integrated with the Duffy rule about that node instead of the regular rule.
  double near_distance = 0.6;
  /// Wielandt deflation of the double layer's flux mode (eigenvalue 2λ of the operator,
  /// moved to 1 + λ; bie_solver.cpp). It leaves the exact solution unchanged.
  bool deflate_flux = true;
  double gmres_tolerance = 1e-9;
  int gmres_restart = 40;
  int gmres_max_iterations = 300;
  Preconditioner preconditioner = Preconditioner::lu;
  /// The LU preconditioner is refactored at the next solve once a solve has needed more than
  /// this many GMRES iterations (it ages as the nodes move with the membrane).
  int preconditioner_refresh = 5;
  ResponseSolve response = ResponseSolve::fused;
};

}  // namespace vekta::stokes
