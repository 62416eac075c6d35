#pragma once
// Accuracy harness of the singular quadrature (docs/validation.md, "Singular quadrature"): the
// single- and double-layer potentials of a density supported on one element e, with a rule under
// test against a reference that integrates every (target, element) pair with a 40 x 24 Duffy rule
// (near_distance large). Supporting the density on one element separates the pairs of e:
//   self: targets at a node of e (the rule about that node, the singular integral),
//   near: other targets within near_distance (the rule about e's nearest node),
//   far:  the rest (the regular rule of far_order points per direction).
// Errors are max |u - u_ref| over the class, relative to max |u_ref| over all targets.
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

#include "stokes/layer_potentials.hpp"
#include "stokes_fixtures.hpp"

namespace vekta::stokes_test {

struct PairErrors {
  double self = 0, near = 0, far = 0;       // single layer
  double self_interior = 0;                 // self pairs whose centre is an interior node of e
  double d_near = 0, d_far = 0, d_all = 0;  // double layer (d_all: every target, smooth u)
};

inline stokes::BieOptions reference_rule_options() {
  stokes::BieOptions o;
  o.singular_radial = 40;
  o.singular_angular = 24;
  o.near_distance = 1e3;  // every pair by a Duffy rule about the nearest node
  return o;
}

/// A smooth vector field of the position, [3, N].
inline Eigen::Matrix3Xd smooth_density(const Eigen::Matrix3Xd& x) {
  Eigen::Matrix3Xd f(3, x.cols());
  for (Eigen::Index k = 0; k < x.cols(); ++k) {
    const Eigen::Vector3d p = x.col(k);
    f.col(k) << 1.0 + 0.5 * std::sin(p(0) + 0.3 * p(2)), std::cos(0.7 * p(1)) - 0.4 * p(0) * p(2),
        0.6 * p(2) + 0.2 * p(1) * p(1);
  }
  return f;
}

/// Errors of the rule of `tables` against the reference `ref`, accumulated (max) over the
/// elements in `elements`; x the geometry of both.
inline PairErrors pair_errors(const stokes::QuadratureTables& tables,
                              const stokes::QuadratureTables& ref, const Eigen::Matrix3Xd& x,
                              const std::vector<int>& elements) {
  const geometry::SurfaceMesh& mesh = tables.mesh();
  const int nn = mesh.nodes_per_element(), n = mesh.n_nodes();
  const stokes::LayerPotentials lp(tables, x, true), lr(ref, x, true);
  const Eigen::Matrix3Xd smooth = smooth_density(x);
  PairErrors out;
  {
    const Eigen::Matrix3Xd a = lp.double_layer(smooth), b = lr.double_layer(smooth);
    out.d_all = (a - b).colwise().norm().maxCoeff() / b.colwise().norm().maxCoeff();
  }
  for (const int e : elements) {
    Eigen::Matrix3Xd f = Eigen::Matrix3Xd::Zero(3, n);
    f.middleCols(Eigen::Index{e} * nn, nn) = smooth.middleCols(Eigen::Index{e} * nn, nn);
    const Eigen::Matrix3Xd s = lp.single_layer(f), sr = lr.single_layer(f);
    const Eigen::Matrix3Xd d = lp.double_layer(f), dr = lr.double_layer(f);
    const double s_scale = sr.colwise().norm().maxCoeff(), d_scale = dr.colwise().norm().maxCoeff();
    for (int t = 0; t < n; ++t) {
      Eigen::Index c = 0;
      const double dist = (x.middleCols(Eigen::Index{e} * nn, nn).colwise() - x.col(t))
                              .colwise()
                              .norm()
                              .minCoeff(&c);
      const int nb = mesh.n_b(), ci = static_cast<int>(c) % nb, cj = static_cast<int>(c) / nb;
      const bool interior = ci > 0 && ci < nb - 1 && cj > 0 && cj < nb - 1;
      const std::vector<stokes::NearPair> pairs = lp.near_pairs(t);
      const bool near = std::any_of(pairs.begin(), pairs.end(),
                                    [&](const stokes::NearPair& p) { return p.element == e; });
      const double es = (s.col(t) - sr.col(t)).norm() / s_scale,
                   ed = (d.col(t) - dr.col(t)).norm() / d_scale;
      if (dist < 1e-12) {
        out.self = std::max(out.self, es);  // the double layer at e's own nodes mixes in -u0 ∮ T·n
        if (interior) out.self_interior = std::max(out.self_interior, es);
      } else if (near) {
        out.near = std::max(out.near, es);
        out.d_near = std::max(out.d_near, ed);
      } else {
        out.far = std::max(out.far, es);
        out.d_far = std::max(out.d_far, ed);
      }
    }
  }
  return out;
}

/// Mean Duffy points per centre node of the rule of `tables`.
inline double points_per_centre(const stokes::QuadratureTables& tables) {
  return static_cast<double>(tables.duffy_rows()) / tables.mesh().nodes_per_element();
}

}  // namespace vekta::stokes_test
