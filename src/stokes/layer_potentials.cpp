#include "stokes/layer_potentials.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "spectral/lagrange.hpp"
#include "stokes/duffy_rule.hpp"

namespace vekta::stokes {

namespace {

int regular_order(const geometry::SurfaceMesh& mesh, const BieOptions& o) {
  return o.far_order > 0 ? o.far_order : mesh.n_b();
}

/// Tensor-product Lagrange rows at points (xi, eta): value, d/dxi, d/deta; each [P, N_B^2].
Eigen::MatrixXd lagrange_rows(const spectral::LagrangeBasis& basis, const Rule2D& rule) {
  const int nb = basis.size();
  const Eigen::MatrixXd a = basis.interpolation_matrix(rule.xi), b = basis.interpolation_matrix(rule.eta);
  Eigen::MatrixXd v(rule.size(), nb * nb);  // [P, N_B^2]: h_i(xi_p) h_j(eta_p)
  for (int j = 0; j < nb; ++j)
    for (int i = 0; i < nb; ++i) v.col(i + nb * j) = a.col(i).cwiseProduct(b.col(j));
  return v;
}

RowMatrix to_rows(const Eigen::MatrixXd& m) { return RowMatrix(m); }

Soa3 soa(const RowMatrix& m, Eigen::Index offset = 0) {
  return {{m.row(0).data() + offset, m.row(1).data() + offset, m.row(2).data() + offset}};
}

}  // namespace

QuadratureTables::QuadratureTables(const geometry::SurfaceMesh& mesh, const BieOptions& options)
    : mesh_(&mesh), options_(options), regular_(mesh, regular_order(mesh, options)) {
  const int nb = mesh.n_b(), nn = nb * nb;
  const spectral::LagrangeBasis basis(mesh.gll().nodes);
  std::vector<Rule2D> rules;
  offset_.assign(1, 0);
  for (int j = 0; j < nb; ++j)
    for (int i = 0; i < nb; ++i) {
      rules.push_back(duffy_rule(mesh.gll().nodes(i), mesh.gll().nodes(j), options.singular_radial,
                                 options.singular_angular, options.singular_grading));
      offset_.push_back(offset_.back() + rules.back().size());
    }
  interp_.resize(offset_.back(), nn);
  weight_.resize(offset_.back());
  for (int c = 0; c < nn; ++c) {
    const Rule2D& r = rules[static_cast<size_t>(c)];
    interp_.middleRows(offset_[static_cast<size_t>(c)], r.size()) = lagrange_rows(basis, r);
    weight_.segment(offset_[static_cast<size_t>(c)], r.size()) = r.w;
  }
}

RowMatrix QuadratureTables::at_duffy_points(const Eigen::MatrixXd& table,
                                            const Eigen::MatrixXd& field) const {
  const Eigen::Index k = field.rows(), ne = mesh_->n_elements(), nn = mesh_->nodes_per_element();
  const Eigen::Index rows = table.rows();
  Eigen::MatrixXd b(nn, k * ne);  // [N_B^2, k N_E]: column e k + c holds component c of element e
  for (Eigen::Index e = 0; e < ne; ++e)
    b.middleCols(e * k, k) = field.middleCols(e * nn, nn).transpose();
  Eigen::MatrixXd prod(rows, k * ne);  // [R, k N_E]
  const Eigen::Index block = 256;
#pragma omp parallel for schedule(static)
  for (Eigen::Index r0 = 0; r0 < rows; r0 += block) {
    const Eigen::Index len = std::min(block, rows - r0);
    prod.middleRows(r0, len).noalias() = table.middleRows(r0, len) * b;
  }
  RowMatrix out(k, ne * rows);
  for (Eigen::Index e = 0; e < ne; ++e)
    for (Eigen::Index c = 0; c < k; ++c) out.row(c).segment(e * rows, rows) = prod.col(e * k + c).transpose();
  return out;
}

LayerPotentials::LayerPotentials(const QuadratureTables& tables, const Eigen::Matrix3Xd& x)
    : tables_(&tables),
      x_(&x),
      n_elements_(tables.mesh().n_elements()),
      per_element_(tables.regular_per_element()),
      duffy_rows_(tables.duffy_rows()) {
  const geometry::SurfaceQuadrature& reg = tables.regular();
  // Regular points: n dS = (t1 x t2) w, dS = |t1 x t2| w.
  const Eigen::Matrix3Xd t1 = reg.d_xi(x), t2 = reg.d_eta(x);
  Eigen::Matrix3Xd cross(3, t1.cols());
  for (Eigen::Index q = 0; q < t1.cols(); ++q) cross.col(q) = t1.col(q).cross(t2.col(q));
  wq_ = cross.colwise().norm().transpose().cwiseProduct(reg.parametric_weights());
  mq_ = to_rows(cross * reg.parametric_weights().asDiagonal());
  xq_ = to_rows(reg.values(x));
  // Duffy points: x, t1 and t2 interpolated from the nodes in one product. The nodal
  // tangents are derivatives of the degree N_B-1 interpolant, so interpolating them is exact.
  const geometry::SurfaceMesh& mesh = tables.mesh();
  Eigen::MatrixXd xt(9, x.cols());  // [9, N]: x, t1, t2
  xt << x, mesh.d_xi(x), mesh.d_eta(x);
  const RowMatrix xtd = tables.at_duffy_points(tables.duffy_interp(), xt);
  const Eigen::Index nd = xtd.cols();
  xd_ = xtd.topRows(3);
  md_.resize(3, nd);
  wd_.resize(nd);
  for (Eigen::Index q = 0; q < nd; ++q) {
    const Eigen::Vector3d c = Eigen::Vector3d(xtd.block<3, 1>(3, q)).cross(Eigen::Vector3d(xtd.block<3, 1>(6, q)));
    const double w = tables.duffy_weights()(q % duffy_rows_);
    md_.col(q) = c * w;
    wd_(q) = c.norm() * w;
  }
  classify_targets();
}

void LayerPotentials::classify_targets() {
  const geometry::SurfaceMesh& mesh = tables_->mesh();
  const Eigen::Matrix3Xd& x = *x_;
  const int nn = mesh.nodes_per_element(), n = mesh.n_nodes();
  centroid_.resize(3, n_elements_);
  radius_.resize(n_elements_);
  size_.resize(n_elements_);
  for (int e = 0; e < n_elements_; ++e) {
    centroid_.col(e) = x.middleCols(e * nn, nn).rowwise().mean();
    radius_(e) = (x.middleCols(e * nn, nn).colwise() - centroid_.col(e)).colwise().norm().maxCoeff();
    size_(e) = std::sqrt(wq_.segment(e * per_element_, per_element_).sum());
  }
  const double near = tables_->options().near_distance;
  std::vector<std::vector<NearPair>> per_target(static_cast<size_t>(n));
#pragma omp parallel for schedule(static)
  for (int t = 0; t < n; ++t) {
    const Eigen::Vector3d x0 = x.col(t);
    for (int e = 0; e < n_elements_; ++e) {
      const double reach = near * size_(e);
      if ((x0 - centroid_.col(e)).norm() - radius_(e) > reach) continue;
      Eigen::Index c = 0;
      const double d = (x.middleCols(e * nn, nn).colwise() - x0).colwise().squaredNorm().minCoeff(&c);
      if (std::sqrt(d) < reach) per_target[static_cast<size_t>(t)].push_back({e, static_cast<int>(c)});
    }
  }
  pair_begin_.assign(1, 0);
  pairs_.clear();
  for (const auto& p : per_target) {
    pairs_.insert(pairs_.end(), p.begin(), p.end());
    pair_begin_.push_back(static_cast<int>(pairs_.size()));
  }
}

std::vector<NearPair> LayerPotentials::near_pairs(int t) const {
  return {pairs_.begin() + pair_begin_[static_cast<size_t>(t)],
          pairs_.begin() + pair_begin_[static_cast<size_t>(t) + 1]};
}

Eigen::Vector3d LayerPotentials::far_stokeslet(int t, const RowMatrix& g) const {
  const Eigen::Vector3d x0 = x_->col(t);
  Eigen::Vector3d acc = Eigen::Vector3d::Zero();
  int k = pair_begin_[static_cast<size_t>(t)];
  const int kend = pair_begin_[static_cast<size_t>(t) + 1];
  for (int e = 0; e < n_elements_; ++e) {
    if (k < kend && pairs_[static_cast<size_t>(k)].element == e) {
      ++k;
      continue;
    }
    const Eigen::Index q0 = Eigen::Index{e} * per_element_;
    acc += stokeslet_sum(soa(xq_, q0), soa(g, q0), per_element_, x0);
  }
  return acc;
}

Eigen::Vector3d LayerPotentials::far_stresslet(int t, const RowMatrix& u, const Eigen::Vector3d& u0) const {
  const Eigen::Vector3d x0 = x_->col(t);
  Eigen::Vector3d acc = Eigen::Vector3d::Zero();
  int k = pair_begin_[static_cast<size_t>(t)];
  const int kend = pair_begin_[static_cast<size_t>(t) + 1];
  for (int e = 0; e < n_elements_; ++e) {
    if (k < kend && pairs_[static_cast<size_t>(k)].element == e) {
      ++k;
      continue;
    }
    const Eigen::Index q0 = Eigen::Index{e} * per_element_;
    acc += stresslet_sum(soa(xq_, q0), soa(mq_, q0), soa(u, q0), per_element_, x0, u0);
  }
  return acc;
}

Eigen::Matrix3Xd LayerPotentials::single_layer(const Eigen::Matrix3Xd& f) const {
  const RowMatrix gq = to_rows(tables_->regular().values(f) * wq_.asDiagonal());
  RowMatrix gd = tables_->at_duffy_points(tables_->duffy_interp(), f);
  for (int c = 0; c < 3; ++c) gd.row(c) = gd.row(c).cwiseProduct(wd_.transpose());
  const int n = static_cast<int>(x_->cols());
  Eigen::Matrix3Xd out(3, n);
#pragma omp parallel for schedule(static)
  for (int t = 0; t < n; ++t) {
    Eigen::Vector3d acc = far_stokeslet(t, gq);
    const Eigen::Vector3d x0 = x_->col(t);
    for (int k = pair_begin_[static_cast<size_t>(t)]; k < pair_begin_[static_cast<size_t>(t) + 1]; ++k) {
      const NearPair& p = pairs_[static_cast<size_t>(k)];
      const Eigen::Index q0 = p.element * duffy_rows_ + tables_->duffy_offset(p.centre);
      const Eigen::Index len = tables_->duffy_offset(p.centre + 1) - tables_->duffy_offset(p.centre);
      acc += stokeslet_sum(soa(xd_, q0), soa(gd, q0), len, x0);
    }
    out.col(t) = acc;
  }
  return out;
}

Eigen::Matrix3Xd LayerPotentials::double_layer(const Eigen::Matrix3Xd& u) const {
  const RowMatrix uq = to_rows(tables_->regular().values(u));
  const RowMatrix ud = tables_->at_duffy_points(tables_->duffy_interp(), u);
  const int n = static_cast<int>(x_->cols());
  Eigen::Matrix3Xd out(3, n);
#pragma omp parallel for schedule(static)
  for (int t = 0; t < n; ++t) {
    const Eigen::Vector3d x0 = x_->col(t), u0 = u.col(t);
    Eigen::Vector3d acc = far_stresslet(t, uq, u0);
    for (int k = pair_begin_[static_cast<size_t>(t)]; k < pair_begin_[static_cast<size_t>(t) + 1]; ++k) {
      const NearPair& p = pairs_[static_cast<size_t>(k)];
      const Eigen::Index q0 = p.element * duffy_rows_ + tables_->duffy_offset(p.centre);
      const Eigen::Index len = tables_->duffy_offset(p.centre + 1) - tables_->duffy_offset(p.centre);
      acc += stresslet_sum(soa(xd_, q0), soa(md_, q0), soa(ud, q0), len, x0, u0);
    }
    // PV∮ u·T·n dS = ∮ (u - u0)·T·n dS + u0 · PV∮ T·n dS, PV∮ T·n dS = -4π I [Pozrikidis1992 eq. 2.3.19]
    out.col(t) = acc - 4.0 * std::numbers::pi * u0;
  }
  return out;
}

}  // namespace vekta::stokes
