#include "stokes/layer_potentials.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <algorithm>

#include "spectral/lagrange.hpp"
#include "stokes/duffy_rule.hpp"

namespace vekta::stokes {

namespace {

int regular_order(const geometry::SurfaceMesh& mesh, const BieOptions& o) {
  return o.far_order > 0 ? o.far_order : mesh.n_b();
}

constexpr int kMaxNb = 16;  // line buffers: N_B <= 16 and K <= 3

/// Contract the fixed direction of a line: G(k, m) = Σ_l hf_l F(k, m + N_B l). fe is the
/// element's column-major [K, N_B^2] block, node i + N_B j for eta-fixed lines (m = i, l = j)
/// and the node-transposed copy (node j + N_B i) for xi-fixed lines; g [N_B][K].
void line_contract(const double* hf, const double* fe, int nb, int k, double* g) {
  const int row = nb * k;
#pragma omp simd
  for (int q = 0; q < row; ++q) g[q] = hf[0] * fe[q];
  for (int l = 1; l < nb; ++l) {
    const double h = hf[l];
    const double* f = fe + l * row;
#pragma omp simd
    for (int q = 0; q < row; ++q) g[q] += h * f[q];
  }
}

/// out[c * stride + p] = Σ_m ht[m * rows + p] g(c, m) for the points p in [0, len) of a line;
/// ht points at the line's first column of a row-major [N_B, rows] table.
void line_points(const double* ht, Eigen::Index rows, Eigen::Index len, const double* g, int nb, int k,
                 double* out, Eigen::Index stride) {
#if defined(__AVX512F__)
  for (Eigen::Index p = 0; p < len; p += 8) {  // 8 points x K components in registers
    const __mmask8 mask = tail_mask(len, p);
    __m512d acc[3];
    for (int c = 0; c < k; ++c) acc[c] = _mm512_setzero_pd();
    for (int m = 0; m < nb; ++m) {
      const __m512d h = _mm512_maskz_loadu_pd(mask, ht + m * rows + p);
      for (int c = 0; c < k; ++c) acc[c] = _mm512_fmadd_pd(h, _mm512_set1_pd(g[m * k + c]), acc[c]);
    }
    for (int c = 0; c < k; ++c) _mm512_mask_storeu_pd(out + c * stride + p, mask, acc[c]);
  }
#else
  for (int c = 0; c < k; ++c) {
    double* o = out + c * stride;
    const double g0 = g[c];
    for (Eigen::Index p = 0; p < len; ++p) o[p] = ht[p] * g0;
    for (int m = 1; m < nb; ++m) {
      const double gm = g[m * k + c];
      const double* h = ht + m * rows;
      for (Eigen::Index p = 0; p < len; ++p) o[p] += h[p] * gm;
    }
  }
#endif
}

RowMatrix to_rows(const Eigen::MatrixXd& m) { return RowMatrix(m); }

}  // namespace

/// The node-transposed copy of a field [K, N]: element column i + N_B j moved to j + N_B i.
Eigen::MatrixXd transpose_nodes(const Eigen::MatrixXd& field, int n_b) {
  Eigen::MatrixXd out(field.rows(), field.cols());
  const Eigen::Index nn = Eigen::Index{n_b} * n_b;
  for (Eigen::Index e = 0; e < field.cols() / nn; ++e)
    for (int j = 0; j < n_b; ++j)
      for (int i = 0; i < n_b; ++i) out.col(e * nn + j + n_b * i) = field.col(e * nn + i + n_b * j);
  return out;
}

namespace {

Soa3 soa(const RowMatrix& m, Eigen::Index offset = 0) {
  return {{m.row(0).data() + offset, m.row(1).data() + offset, m.row(2).data() + offset}};
}

}  // namespace

QuadratureTables::QuadratureTables(const geometry::SurfaceMesh& mesh, const BieOptions& options)
    : mesh_(&mesh), options_(options), regular_(mesh, regular_order(mesh, options)) {
  const int nb = mesh.n_b(), nn = nb * nb;
  if (nb > kMaxNb) throw std::invalid_argument("QuadratureTables: N_B > 16");
  const spectral::LagrangeBasis basis(mesh.gll().nodes);
  std::vector<Rule2D> rules;
  offset_.assign(1, 0);
  line_offset_.assign(1, 0);
  for (int j = 0; j < nb; ++j)
    for (int i = 0; i < nb; ++i) {
      rules.push_back(duffy_rule(mesh.gll().nodes(i), mesh.gll().nodes(j), options.singular_radial,
                                 options.singular_angular, options.singular_grading));
      offset_.push_back(offset_.back() + rules.back().size());
      line_offset_.push_back(line_offset_.back() + rules.back().lines.size());
    }
  const Eigen::Index rows = offset_.back();
  Eigen::VectorXd fixed(static_cast<Eigen::Index>(line_offset_.back())), varying(rows);
  weight_.resize(rows);
  for (int c = 0; c < nn; ++c) {
    const Rule2D& r = rules[static_cast<size_t>(c)];
    const Eigen::Index r0 = offset_[static_cast<size_t>(c)];
    weight_.segment(r0, r.size()) = r.w;
    for (const RuleLine& l : r.lines) {
      const Eigen::Index ln = static_cast<Eigen::Index>(lines_.size());
      fixed(ln) = l.eta_fixed ? r.eta(l.begin) : r.xi(l.begin);  // shared by the whole line
      for (Eigen::Index p = l.begin; p < l.end; ++p) varying(r0 + p) = l.eta_fixed ? r.xi(p) : r.eta(p);
      lines_.push_back({l.eta_fixed, r0 + l.begin, r0 + l.end});
    }
  }
  line_h_ = basis.interpolation_matrix(fixed);
  line_dh_ = basis.derivative_matrix(fixed);
  point_h_ = basis.interpolation_matrix(varying).transpose();
  point_dh_ = basis.derivative_matrix(varying).transpose();
}

void QuadratureTables::interpolate(int c, const double* fe, const double* fe_t, int k, double* out,
                                   Eigen::Index stride) const {
  const int nb = mesh_->n_b();
  const Eigen::Index rows = duffy_rows(), r0 = duffy_offset(c);
  double g[kMaxNb * 3];
  for (size_t l = line_offset_[static_cast<size_t>(c)]; l < line_offset_[static_cast<size_t>(c) + 1]; ++l) {
    const RuleLine& line = lines_[l];
    line_contract(line_h_.row(static_cast<Eigen::Index>(l)).data(), line.eta_fixed ? fe : fe_t, nb, k, g);
    line_points(point_h_.data() + line.begin, rows, line.end - line.begin, g, nb, k, out + (line.begin - r0), stride);
  }
}

void QuadratureTables::interpolate_geometry(int c, const double* xe, const double* xe_t, double* out,
                                            Eigen::Index stride) const {
  const int nb = mesh_->n_b();
  const Eigen::Index rows = duffy_rows(), r0 = duffy_offset(c);
  double g[kMaxNb * 3], dg[kMaxNb * 3];
  for (size_t l = line_offset_[static_cast<size_t>(c)]; l < line_offset_[static_cast<size_t>(c) + 1]; ++l) {
    const RuleLine& line = lines_[l];
    const Eigen::Index li = static_cast<Eigen::Index>(l), len = line.end - line.begin;
    line_contract(line_h_.row(li).data(), line.eta_fixed ? xe : xe_t, nb, 3, g);
    line_contract(line_dh_.row(li).data(), line.eta_fixed ? xe : xe_t, nb, 3, dg);
    double* o = out + (line.begin - r0);
    // along the line: d/d(varying) = h'(varying)·G; across: d/d(fixed) = h(varying)·G'
    double* along = o + (line.eta_fixed ? 3 : 6) * stride;
    double* across = o + (line.eta_fixed ? 6 : 3) * stride;
    line_points(point_h_.data() + line.begin, rows, len, g, nb, 3, o, stride);
    line_points(point_dh_.data() + line.begin, rows, len, g, nb, 3, along, stride);
    line_points(point_h_.data() + line.begin, rows, len, dg, nb, 3, across, stride);
  }
}

LayerPotentials::LayerPotentials(const QuadratureTables& tables, const Eigen::Matrix3Xd& x,
                                 bool store_duffy_geometry, const NearField* near)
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
  x_t_ = transpose_nodes(x, tables.mesh().n_b());
  if (near) {
    const int nn = tables.mesh().nodes_per_element();
    const auto foreign = [&](const NearPair& p) {
      return p.element < 0 || p.element >= n_elements_ || p.centre < 0 || p.centre >= nn;
    };
    if (near->pair_begin.size() != static_cast<size_t>(x.cols()) + 1 ||
        near->pair_begin.back() != static_cast<int>(near->pairs.size()) ||
        std::any_of(near->pairs.begin(), near->pairs.end(), foreign))
      throw std::invalid_argument("LayerPotentials: the near field is of another mesh");
    near_ = *near;
  } else {
    classify_targets();
  }
  index_instances();
  if (!store_duffy_geometry) return;
  const int nn = tables.mesh().nodes_per_element();
  const Eigen::Index nd = Eigen::Index{n_elements_} * duffy_rows_, len = max_rule();
  xd_.resize(7, nd);
#pragma omp parallel
  {
    RowMatrix buf(9, len);
#pragma omp for schedule(static)
    for (int task = 0; task < nn * n_elements_; ++task) {
      const int c = task / n_elements_, e = task % n_elements_;
      const Eigen::Index q0 = e * duffy_rows_ + tables.duffy_offset(c);
      const Eigen::Index n = tables.duffy_offset(c + 1) - tables.duffy_offset(c);
      duffy_geometry(c, e, buf.data(), len);
      for (int r = 0; r < 7; ++r) xd_.row(r).segment(q0, n) = buf.row(r).head(n);
    }
  }
}

Eigen::Index LayerPotentials::max_rule() const {
  Eigen::Index m = 0;
  for (int c = 0; c < tables_->mesh().nodes_per_element(); ++c)
    m = std::max(m, tables_->duffy_offset(c + 1) - tables_->duffy_offset(c));
  return m;
}

void LayerPotentials::duffy_geometry(int c, int e, double* buf, Eigen::Index stride) const {
  const int nn = tables_->mesh().nodes_per_element();
  tables_->interpolate_geometry(c, x_->col(Eigen::Index{e} * nn).data(), x_t_.col(Eigen::Index{e} * nn).data(), buf,
                                stride);
  const Eigen::Index n = tables_->duffy_offset(c + 1) - tables_->duffy_offset(c);
  const double* w = tables_->duffy_weights().data() + tables_->duffy_offset(c);
  double* b = buf;
  const Eigen::Index s = stride;
#pragma omp simd
  for (Eigen::Index q = 0; q < n; ++q) {  // n dS = (x_xi × x_eta) w, dS = |x_xi × x_eta| w
    const double ax = b[3 * s + q], ay = b[4 * s + q], az = b[5 * s + q];
    const double bx = b[6 * s + q], by = b[7 * s + q], bz = b[8 * s + q];
    const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
    b[3 * s + q] = cx * w[q];
    b[4 * s + q] = cy * w[q];
    b[5 * s + q] = cz * w[q];
    b[6 * s + q] = std::sqrt(cx * cx + cy * cy + cz * cz) * w[q];
  }
}

void LayerPotentials::index_instances() {
  // Counting sort of the pairs by instance c N_E + e; within an instance, pair order.
  const int ni = tables_->mesh().nodes_per_element() * n_elements_;
  inst_begin_.assign(static_cast<size_t>(ni) + 1, 0);
  pair_target_.resize(near_.pairs.size());
  for (size_t t = 0; t + 1 < near_.pair_begin.size(); ++t)
    for (int k = near_.pair_begin[t]; k < near_.pair_begin[t + 1]; ++k) pair_target_[static_cast<size_t>(k)] = static_cast<int>(t);
  for (const NearPair& p : near_.pairs) ++inst_begin_[static_cast<size_t>(p.centre * n_elements_ + p.element) + 1];
  for (int i = 0; i < ni; ++i) inst_begin_[static_cast<size_t>(i) + 1] += inst_begin_[static_cast<size_t>(i)];
  std::vector<int> fill(inst_begin_.begin(), inst_begin_.end() - 1);
  inst_pairs_.resize(near_.pairs.size());
  for (size_t k = 0; k < near_.pairs.size(); ++k) {
    const NearPair& p = near_.pairs[k];
    inst_pairs_[static_cast<size_t>(fill[static_cast<size_t>(p.centre * n_elements_ + p.element)]++)] = static_cast<int>(k);
  }
}

void LayerPotentials::classify_targets() {
  const geometry::SurfaceMesh& mesh = tables_->mesh();
  const Eigen::Matrix3Xd& x = *x_;
  const int nn = mesh.nodes_per_element(), n = mesh.n_nodes();
  Eigen::Matrix3Xd centroid(3, n_elements_);  // element centroids
  Eigen::VectorXd radius(n_elements_), size(n_elements_);  // max node distance from it; sqrt(area)
  for (int e = 0; e < n_elements_; ++e) {
    centroid.col(e) = x.middleCols(e * nn, nn).rowwise().mean();
    radius(e) = (x.middleCols(e * nn, nn).colwise() - centroid.col(e)).colwise().norm().maxCoeff();
    size(e) = std::sqrt(wq_.segment(e * per_element_, per_element_).sum());
  }
  const double near = tables_->options().near_distance;
  std::vector<std::vector<NearPair>> per_target(static_cast<size_t>(n));
#pragma omp parallel for schedule(static)
  for (int t = 0; t < n; ++t) {
    const Eigen::Vector3d x0 = x.col(t);
    for (int e = 0; e < n_elements_; ++e) {
      const double reach = near * size(e);
      if ((x0 - centroid.col(e)).norm() - radius(e) > reach) continue;
      Eigen::Index c = 0;
      const double d = (x.middleCols(e * nn, nn).colwise() - x0).colwise().squaredNorm().minCoeff(&c);
      if (std::sqrt(d) < reach) per_target[static_cast<size_t>(t)].push_back({e, static_cast<int>(c)});
    }
  }
  near_.pair_begin.assign(1, 0);
  near_.pairs.clear();
  for (const auto& p : per_target) {
    near_.pairs.insert(near_.pairs.end(), p.begin(), p.end());
    near_.pair_begin.push_back(static_cast<int>(near_.pairs.size()));
  }
}

std::vector<NearPair> LayerPotentials::near_pairs(int t) const {
  return {near_.pairs.begin() + near_.pair_begin[static_cast<size_t>(t)],
          near_.pairs.begin() + near_.pair_begin[static_cast<size_t>(t) + 1]};
}

template <class ElementSum>
Eigen::Vector3d LayerPotentials::sum_far_elements(int t, ElementSum&& element_sum) const {
  // The near pairs of target t are sorted by element: skip those, sum the regular rule elsewhere.
  Eigen::Vector3d acc = Eigen::Vector3d::Zero();
  int k = near_.pair_begin[static_cast<size_t>(t)];
  const int kend = near_.pair_begin[static_cast<size_t>(t) + 1];
  for (int e = 0; e < n_elements_; ++e) {
    if (k < kend && near_.pairs[static_cast<size_t>(k)].element == e) {
      ++k;
      continue;
    }
    acc += element_sum(Eigen::Index{e} * per_element_);
  }
  return acc;
}

Eigen::Vector3d LayerPotentials::far_stokeslet(int t, const RowMatrix& g) const {
  const Eigen::Vector3d x0 = x_->col(t);
  return sum_far_elements(t, [&](Eigen::Index q0) {
    return stokeslet_sum(soa(xq_, q0), soa(g, q0), per_element_, x0);
  });
}

Eigen::Vector3d LayerPotentials::far_stresslet(int t, const RowMatrix& u, const Eigen::Vector3d& u0) const {
  const Eigen::Vector3d x0 = x_->col(t);
  return sum_far_elements(t, [&](Eigen::Index q0) {
    return stresslet_sum(soa(xq_, q0), soa(mq_, q0), soa(u, q0), per_element_, x0, u0);
  });
}

Eigen::Matrix3Xd LayerPotentials::single_layer(const Eigen::Matrix3Xd& f) const {
  const RowMatrix gq = to_rows(tables_->regular().values(f) * wq_.asDiagonal());
  const int nn = tables_->mesh().nodes_per_element(), n = static_cast<int>(x_->cols());
  const Eigen::Index len = max_rule();
  Eigen::Matrix3Xd near(3, static_cast<Eigen::Index>(near_.pairs.size()));  // Duffy part of each pair
  const Eigen::MatrixXd f_t = transpose_nodes(f, tables_->mesh().n_b());
#pragma omp parallel
  {
    RowMatrix buf(12, len);  // x, n dS, dS (rows 0-6, scratch to 8), Δf dS (9-11)
#pragma omp for schedule(static)
    for (int task = 0; task < nn * n_elements_; ++task) {
      const int c = task / n_elements_, e = task % n_elements_;
      if (inst_begin_[static_cast<size_t>(task)] == inst_begin_[static_cast<size_t>(task) + 1]) continue;
      const Eigen::Index q0 = e * duffy_rows_ + tables_->duffy_offset(c);
      const Eigen::Index m = tables_->duffy_offset(c + 1) - tables_->duffy_offset(c);
      if (xd_.size() > 0) {
        for (int r = 0; r < 7; ++r) buf.row(r).head(m) = xd_.row(r).segment(q0, m);
      } else {
        duffy_geometry(c, e, buf.data(), len);
      }
      tables_->interpolate(c, f.col(Eigen::Index{e} * nn).data(), f_t.col(Eigen::Index{e} * nn).data(), 3,
                           buf.row(9).data(), len);
      for (int r = 9; r < 12; ++r) buf.row(r).head(m) = buf.row(r).head(m).cwiseProduct(buf.row(6).head(m));
      for (int k = inst_begin_[static_cast<size_t>(task)]; k < inst_begin_[static_cast<size_t>(task) + 1]; ++k) {
        const int pk = inst_pairs_[static_cast<size_t>(k)];
        near.col(pk) = stokeslet_sum(soa(buf, 0), {{buf.row(9).data(), buf.row(10).data(), buf.row(11).data()}}, m,
                                     x_->col(pair_target_[static_cast<size_t>(pk)]));
      }
    }
  }
  Eigen::Matrix3Xd out(3, n);
#pragma omp parallel for schedule(static)
  for (int t = 0; t < n; ++t) {
    Eigen::Vector3d acc = far_stokeslet(t, gq);
    for (int k = near_.pair_begin[static_cast<size_t>(t)]; k < near_.pair_begin[static_cast<size_t>(t) + 1]; ++k) acc += near.col(k);
    out.col(t) = acc;
  }
  return out;
}

Eigen::Matrix3Xd LayerPotentials::double_layer(const Eigen::Matrix3Xd& u) const {
  if (xd_.size() == 0) throw std::logic_error("LayerPotentials::double_layer needs stored Duffy geometry");
  const RowMatrix uq = to_rows(tables_->regular().values(u));
  const int nn = tables_->mesh().nodes_per_element(), n = static_cast<int>(x_->cols());
  const Eigen::Index len = max_rule(), nd = xd_.cols();
  Eigen::Matrix3Xd near(3, static_cast<Eigen::Index>(near_.pairs.size()));
  const Eigen::MatrixXd u_t = transpose_nodes(u, tables_->mesh().n_b());
#pragma omp parallel
  {
    RowMatrix buf(3, len);  // u at the rule points
#pragma omp for schedule(static)
    for (int task = 0; task < nn * n_elements_; ++task) {
      const int c = task / n_elements_, e = task % n_elements_;
      if (inst_begin_[static_cast<size_t>(task)] == inst_begin_[static_cast<size_t>(task) + 1]) continue;
      const Eigen::Index q0 = e * duffy_rows_ + tables_->duffy_offset(c);
      const Eigen::Index m = tables_->duffy_offset(c + 1) - tables_->duffy_offset(c);
      tables_->interpolate(c, u.col(Eigen::Index{e} * nn).data(), u_t.col(Eigen::Index{e} * nn).data(), 3,
                           buf.data(), len);
      const double* xd = xd_.data() + q0;
      const Soa3 xs{{xd, xd + nd, xd + 2 * nd}}, ms{{xd + 3 * nd, xd + 4 * nd, xd + 5 * nd}};
      for (int k = inst_begin_[static_cast<size_t>(task)]; k < inst_begin_[static_cast<size_t>(task) + 1]; ++k) {
        const int pk = inst_pairs_[static_cast<size_t>(k)], t = pair_target_[static_cast<size_t>(pk)];
        near.col(pk) = stresslet_sum(xs, ms, soa(buf, 0), m, x_->col(t), u.col(t));
      }
    }
  }
  Eigen::Matrix3Xd out(3, n);
#pragma omp parallel for schedule(static)
  for (int t = 0; t < n; ++t) {
    const Eigen::Vector3d u0 = u.col(t);
    Eigen::Vector3d acc = far_stresslet(t, uq, u0);
    for (int k = near_.pair_begin[static_cast<size_t>(t)]; k < near_.pair_begin[static_cast<size_t>(t) + 1]; ++k) acc += near.col(k);
    // PV∮ u·T·n dS = ∮ (u - u0)·T·n dS + u0 · PV∮ T·n dS, PV∮ T·n dS = -4π I [Pozrikidis1992 eq. 2.3.19]
    out.col(t) = acc - 4.0 * std::numbers::pi * u0;
  }
  return out;
}

double LayerPotentials::normal_flux(const Eigen::Matrix3Xd& u) const {
  const Eigen::MatrixXd uq = tables_->regular().values(u);
  return (uq.array() * mq_.array()).sum();
}

}  // namespace vekta::stokes
