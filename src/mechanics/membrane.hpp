#pragma once
// Membrane load of an elastic capsule: Δf = -∇s·τ (dissertation eqs. 2.5-2.6; docs/method.md §3),
// with the membrane laws, reference geometry and smoothing of this layer, and an optional
// bending resistance (dissertation §2.3).
#include <Eigen/Core>

#include "geometry/surface_mesh.hpp"
#include "mechanics/membrane_law.hpp"
#include "mechanics/reference_geometry.hpp"
#include "mechanics/smoother.hpp"
#include "mechanics/stretch.hpp"

namespace vekta::mechanics {

/// Membrane state at every node, layout of SurfaceMesh.
struct MembraneState {
  Eigen::Matrix3Xd load;          // Δf, traction in units of G_s/l, shape [3, N]
  Eigen::VectorXd tension_min;    // min(tau_1, tau_2), units of G_s, shape [N]
  Eigen::VectorXd tension_max;    // max(tau_1, tau_2), units of G_s, shape [N]
  Eigen::VectorXd stretch1;       // larger principal stretch, after prestress, shape [N]
  Eigen::VectorXd stretch2;       // smaller principal stretch, after prestress, shape [N]
  Eigen::VectorXd area_dilation;  // J_s = l1 l2 against the reference, without prestress, [N]
  Eigen::Matrix3Xd normal;        // outward unit normal of each copy (its element's), [3, N]
};

/// The C0 interior ("hinge") penalty on the normal jumps across element edges (units of G_s l).
/// A membrane without bending stiffness has no other resistance to the hinge (kink) modes at
/// edges under compression (docs/validation.md, erythrocyte stability).
///   from_rest = true:  E_h = (k/2) ∫_edges (ψ - Ψ)² dS_ref, ψ the signed fold across the edge
///                      (the normal jump's component across it, 2 sin(θ/2) for a fold angle θ,
///                      positive where convex; membrane.cpp) and Ψ its value on the reference
///                      shape: the reference carries no hinge load, so a resting cell stays put,
///                      and the energy is invariant under rigid motions and smooth where a fold
///                      changes sign (as the dimple's edges do when the cell tank-treads).
///   from_rest = false: E_h = (k/2) ∫_edges |[[n]]|² dS_ref, measured from a smooth surface
///                      (the default), which loads the reference's own small jumps and so
///                      smooths them; measured from them instead, a compressed membrane folds
///                      where they are (the normal cell at Ca 0.35 from rest, (10,6), collapses
///                      at t = 5.18 with from_rest, converges without; docs/validation.md §E).
struct HingePenalty {
  double k = 0.0;          // 0: off
  bool from_rest = false;  // [numerics] hinge_reference = "rest" (true) or "flat" (the default)
};

/// Bending resistance measured from the reference shape's curvature (dissertation §2.3, eq. 18
/// for κ): E_b = 2κ ∫ (H - H_R)² dS = (κ/2) ∫ (2H - 2H_R)² dS over the deformed surface, with
/// H = ½ t^a·∂_a ñ from the node director ñ (reference_geometry.hpp, Director) within each
/// element, and H_R the same on the reference shape at the same material point
/// (ReferenceGeometry::mean_curvature): Helfrich's energy with the resting shape's spontaneous
/// curvature 2H_R, so a resting cell carries no bending load. Discretely
/// E_b = Σ_copies W_q 2κ (H - H_R)² √a, the GLL rule of the elastic energy; its gradient is added
/// like the hinge penalty's (per copy, before the copies are summed). κ = E_B / (G_s l²) (units
/// of G_s l²): 3.8e-3 for the dissertation's E_B = 1.8e-19 J at 6 µN/m and l = a_eq (§2.4); 0
/// (off, the default) is the dissertation's erythrocyte model, where the adaptive prestress
/// stands in for bending (§6.2).
struct Bending {
  double kappa = 0.0;  // [cell] bending_modulus; 0: off
};

/// Δf = -∇s·τ at the nodes of `x` (shape [3, N]). Prestress `alpha` enters as `form` says:
/// by default it multiplies both principal stretches by (1 + alpha) (dissertation §6.2). The
/// divergence uses the conservative identity ∇s·τ = (1/√a) ∂_a (√a τ·t^a) (docs/method.md §3) in
/// weak form: the nodal virtual-work force Σ_q W_q √a τ·t^a ∂_a h_p, summed over coincident copies
/// and divided by the lumped area, so the load is continuous (the same at every copy) and the
/// discrete elastic operator is symmetric (membrane.cpp).
/// The forces of `hinge` and `bending` are added when their k, κ > 0.
MembraneState compute_membrane_state(const geometry::SurfaceMesh& mesh,
                                     const ReferenceGeometry& ref, const Eigen::Matrix3Xd& x,
                                     const MembraneLaw& law, double alpha,
                                     const HingePenalty& hinge = {}, const Bending& bending = {},
                                     PrestressForm form = PrestressForm::stretch);

/// The hinge penalty energy E_h of `x` and its per-copy gradient ∂E_h/∂x_c (before the
/// coincident copies are summed; its contribution to the load, which is +∂E/∂x per lumped
/// area, like the membrane's), shape [3, N]: for tests and diagnostics.
double hinge_energy(const geometry::SurfaceMesh& mesh, const ReferenceGeometry& ref,
                    const Eigen::Matrix3Xd& x, const HingePenalty& hinge);
Eigen::Matrix3Xd hinge_nodal_force(const geometry::SurfaceMesh& mesh, const ReferenceGeometry& ref,
                                   const Eigen::Matrix3Xd& x, const HingePenalty& hinge);

/// The bending energy E_b of `x` and its per-copy gradient ∂E_b/∂x_c (before the coincident
/// copies are summed), shape [3, N]: for tests and diagnostics.
double bending_energy(const geometry::SurfaceMesh& mesh, const ReferenceGeometry& ref,
                      const Eigen::Matrix3Xd& x, const Bending& bending);
Eigen::Matrix3Xd bending_nodal_force(const geometry::SurfaceMesh& mesh,
                                     const ReferenceGeometry& ref, const Eigen::Matrix3Xd& x,
                                     const Bending& bending);

/// Extreme principal tension over the surface and where it occurs.
struct TensionExtreme {
  double value;              // units of G_s
  int node;                  // column in the mesh layout
  Eigen::Vector3d position;  // node position, units of l
};
TensionExtreme tension_minimum(const MembraneState& s, const Eigen::Matrix3Xd& x);
TensionExtreme tension_maximum(const MembraneState& s, const Eigen::Matrix3Xd& x);

}  // namespace vekta::mechanics
