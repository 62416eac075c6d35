#pragma once
// Quadrature on the parametric square [-1,1]^2 for integrands singular (1/r) or nearly
// singular at a point c of the square [MuldowneyHigdon1995 §3; Duffy 1982].
//
// The square is split into triangles with their apex at c, one per side of the square; a
// triangle whose side passes through c has zero area and is dropped (c on an edge: 3 triangles,
// c at a corner: 2). Triangle (c, A, B) is mapped from (s, t) in [0,1]^2 by
//   x = c + σ (A + t (B - A) - c),  σ = s^g,
// with Jacobian 2|cAB| σ dσ/ds = 2|cAB| g s^{2g-1}. The factor σ cancels the 1/r of the
// Stokeslet, so the integrand is smooth in (s, t); the grading g > 1 clusters points near c so
// that a target just off the square (a neighbour across an edge) is resolved as well.
#include <Eigen/Core>
#include <vector>

namespace vekta::stokes {

/// Points [begin, end) of a rule that share one parametric coordinate: eta (eta_fixed) or xi.
/// A Duffy triangle whose base is a side eta = ±1 maps the radial ring s to the line
/// eta = eta_c + σ(s) (±1 - eta_c) (likewise xi for the sides xi = ±1), so interpolating a
/// tensor-product field on a line costs N_B^2 once plus N_B per point instead of N_B^2 per point.
struct RuleLine {
  bool eta_fixed;
  Eigen::Index begin, end;
};

/// Points (xi, eta) and parametric weights of a 2-D rule on [-1,1]^2; shapes [P]. Points are
/// ordered line by line; `lines` partitions [0, P).
struct Rule2D {
  Eigen::VectorXd xi, eta, w;
  std::vector<RuleLine> lines;
  Eigen::Index size() const { return w.size(); }
};

/// Duffy rule about c = (xi_c, eta_c): n_radial Gauss-Legendre points in s and n_angular in t
/// per non-degenerate triangle, radial grading exponent `grading`.
Rule2D duffy_rule(double xi_c, double eta_c, int n_radial, int n_angular, double grading);

}  // namespace vekta::stokes
