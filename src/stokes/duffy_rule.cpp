#include "stokes/duffy_rule.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "spectral/quadrature.hpp"

namespace vekta::stokes {

namespace {

constexpr double kAngularPerDegree =
    0.8;  // sized rule: points per piece = ceil(0.8 (N_B-1) μ_max) + 3
constexpr int kAngularBase = 3;

/// Points t in [0,1] along side AB and weights dt, clustered about the foot of the
/// perpendicular from c by the sinh map δ = h sinh μ (Johnston & Elliott 2005): the Duffy
/// integrand of a 1/r kernel behaves like h / sqrt(δ² + h²) along the side, with h the
/// distance from c to the side, and is constant in μ. n_piece(reach, mu_max) gives the number of
/// Gauss-Legendre points on the piece of the side of length `reach` on one side of the foot.
template <class PieceCount>
void side_points(const Eigen::Vector2d& c, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 PieceCount&& n_piece, std::vector<double>& t, std::vector<double>& wt) {
  const Eigen::Vector2d ab = b - a;
  const double len = ab.norm();
  const double foot = std::clamp((c - a).dot(ab) / len, 0.0, len);
  const double h = std::abs((c - a)(0) * ab(1) - (c - a)(1) * ab(0)) / len;
  for (const double sign : {-1.0, 1.0}) {  // the pieces before and after the foot
    const double reach = sign < 0 ? foot : len - foot;
    if (reach < 1e-14 * len) continue;
    const double mu_max = std::asinh(reach / h);
    const spectral::Rule1D gt = spectral::gauss_legendre(n_piece(reach, h, mu_max));
    for (Eigen::Index k = 0; k < gt.nodes.size(); ++k) {
      const double mu = 0.5 * mu_max * (gt.nodes(k) + 1.0);
      const double delta = h * std::sinh(mu);
      t.push_back((foot + sign * delta) / len);
      wt.push_back(0.5 * mu_max * gt.weights(k) * h * std::cosh(mu) / len);
    }
  }
}

/// The Duffy rule about c with n_radial(h, ray) radial points and grading g on the triangle
/// whose side has height h from c and whose longest ray has length `ray`, and n_piece points
/// per piece of each side (side_points).
template <class RadialCount, class PieceCount>
Rule2D build(double xi_c, double eta_c, double grading, RadialCount&& n_radial,
             PieceCount&& n_piece) {
  const Eigen::Vector2d c(xi_c, eta_c);
  const Eigen::Vector2d corner[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  std::vector<double> xi, eta, w;
  std::vector<RuleLine> lines;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d a = corner[k], b = corner[(k + 1) % 4];
    const Eigen::Vector2d ca = a - c, ab = b - a;
    const double area = 0.5 * std::abs(ca(0) * ab(1) - ca(1) * ab(0));
    if (area < 1e-12) continue;  // c lies on this side: degenerate triangle
    std::vector<double> ts, wts;
    side_points(c, a, b, n_piece, ts, wts);
    const spectral::Rule1D gs = spectral::gauss_legendre(
        n_radial(2.0 * area / ab.norm(), std::max(ca.norm(), (b - c).norm())));
    // Radial ring outer, so that each ring is one line of fixed eta (k = 0, 2) or xi (k = 1, 3).
    for (Eigen::Index is = 0; is < gs.nodes.size(); ++is) {
      const double s = 0.5 * (gs.nodes(is) + 1.0);
      const double sigma = std::pow(s, grading);
      // (1/2) maps the [-1,1] GL weight in s to [0,1]; 2|cAB| g s^{2g-1} is the Jacobian.
      const double jac = 2.0 * area * grading * std::pow(s, 2.0 * grading - 1.0);
      lines.push_back({k % 2 == 0, static_cast<Eigen::Index>(w.size()), 0});
      for (size_t it = 0; it < ts.size(); ++it) {
        const Eigen::Vector2d p = c + sigma * (a + ts[it] * ab - c);
        xi.push_back(p(0));
        eta.push_back(p(1));
        w.push_back(0.5 * gs.weights(is) * wts[it] * jac);
      }
      lines.back().end = static_cast<Eigen::Index>(w.size());
    }
  }
  Rule2D r;
  r.xi = Eigen::Map<Eigen::VectorXd>(xi.data(), static_cast<Eigen::Index>(xi.size()));
  r.eta = Eigen::Map<Eigen::VectorXd>(eta.data(), static_cast<Eigen::Index>(eta.size()));
  r.w = Eigen::Map<Eigen::VectorXd>(w.data(), static_cast<Eigen::Index>(w.size()));
  r.lines = std::move(lines);
  return r;
}

}  // namespace

Rule2D duffy_rule(double xi_c, double eta_c, int n_radial, int n_angular, double grading) {
  return build(
      xi_c, eta_c, grading, [&](double, double) { return n_radial; },
      [&](double, double, double) { return n_angular; });
}

Rule2D sized_duffy_rule(double xi_c, double eta_c, int n_b) {
  // The sizing and its measurements: duffy_rule.hpp.
  constexpr double kOnSide = 1e-12;
  const bool boundary = std::abs(xi_c) > 1.0 - kOnSide || std::abs(eta_c) > 1.0 - kOnSide;
  const int degree = std::max(n_b - 1, 1);
  const int n_radial = boundary ? 2 * n_b : n_b + 1;
  return build(
      xi_c, eta_c, boundary ? 2.0 : 1.0, [&](double, double) { return n_radial; },
      [&](double, double, double mu_max) {
        return std::clamp(
            static_cast<int>(std::ceil(kAngularPerDegree * degree * mu_max)) + kAngularBase, 2, 64);
      });
}

}  // namespace vekta::stokes
