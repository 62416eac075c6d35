#include "stokes/layer_potentials.hpp"

#include <omp.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "spectral/lagrange.hpp"
#include "stokes/duffy_rule.hpp"

namespace vekta::stokes {

namespace {

int regular_order(const geometry::SurfaceMesh& mesh, const BieOptions& o) {
  return o.far_order > 0 ? o.far_order : mesh.n_b();
}

constexpr int kMaxNb = kMaxPoints;  // line buffers: N_B <= kMaxPoints and K <= kMaxK
constexpr int kMaxK = 6;            // components interpolated at once: two 3-vector fields

#if defined(__AVX512F__)
/// line_contract (below) with the row of N_B K values of G held in V vectors of registers (a
/// loop over the row keeps G in memory, a store-to-load chain per l), and with D = 2 also G'
/// from dhf (one load of F for both). The products and the order of the sums are those of the
/// scalar loop.
template <int V, int D>
void line_contract_v(const double* hf, const double* dhf, const double* fe, int nb, int k,
                     double* g, double* dg) {
  const int row = nb * k;
  const __mmask8 last = tail_mask(row, 8 * (V - 1));
  __m512d acc[D][V];
#pragma GCC unroll 12
  for (int v = 0; v < V; ++v) {
    const __m512d f = _mm512_maskz_loadu_pd(v == V - 1 ? last : 0xFF, fe + 8 * v);
    acc[0][v] = _mm512_mul_pd(_mm512_set1_pd(hf[0]), f);
    if constexpr (D == 2) acc[1][v] = _mm512_mul_pd(_mm512_set1_pd(dhf[0]), f);
  }
  for (int l = 1; l < nb; ++l) {
    const __m512d h = _mm512_set1_pd(hf[l]);
    const __m512d dh = D == 2 ? _mm512_set1_pd(dhf[l]) : h;
#pragma GCC unroll 12
    for (int v = 0; v < V; ++v) {
      const __m512d f = _mm512_maskz_loadu_pd(v == V - 1 ? last : 0xFF, fe + l * row + 8 * v);
      acc[0][v] = _mm512_fmadd_pd(h, f, acc[0][v]);
      if constexpr (D == 2) acc[1][v] = _mm512_fmadd_pd(dh, f, acc[1][v]);
    }
  }
#pragma GCC unroll 12
  for (int v = 0; v < V; ++v) {
    _mm512_mask_storeu_pd(g + 8 * v, v == V - 1 ? last : 0xFF, acc[0][v]);
    if constexpr (D == 2) _mm512_mask_storeu_pd(dg + 8 * v, v == V - 1 ? last : 0xFF, acc[1][v]);
  }
}

template <int D>
void line_contract_d(const double* hf, const double* dhf, const double* fe, int nb, int k,
                     double* g, double* dg) {
  switch ((nb * k + 7) / 8) {  // N_B K <= 96
    case 1:
      return line_contract_v<1, D>(hf, dhf, fe, nb, k, g, dg);
    case 2:
      return line_contract_v<2, D>(hf, dhf, fe, nb, k, g, dg);
    case 3:
      return line_contract_v<3, D>(hf, dhf, fe, nb, k, g, dg);
    case 4:
      return line_contract_v<4, D>(hf, dhf, fe, nb, k, g, dg);
    case 5:
      return line_contract_v<5, D>(hf, dhf, fe, nb, k, g, dg);
    case 6:
      return line_contract_v<6, D>(hf, dhf, fe, nb, k, g, dg);
    case 7:
      return line_contract_v<7, D>(hf, dhf, fe, nb, k, g, dg);
    case 8:
      return line_contract_v<8, D>(hf, dhf, fe, nb, k, g, dg);
    case 9:
      return line_contract_v<9, D>(hf, dhf, fe, nb, k, g, dg);
    case 10:
      return line_contract_v<10, D>(hf, dhf, fe, nb, k, g, dg);
    case 11:
      return line_contract_v<11, D>(hf, dhf, fe, nb, k, g, dg);
    default:
      return line_contract_v<12, D>(hf, dhf, fe, nb, k, g, dg);
  }
}
#else
void line_contract_scalar(const double* hf, const double* fe, int nb, int k, double* g) {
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
#endif

/// Contract the fixed direction of a line: G(k, m) = Σ_l hf_l F(k, m + N_B l). fe is the
/// element's column-major [K, N_B^2] block, node i + N_B j for eta-fixed lines (m = i, l = j)
/// and the node-transposed copy (node j + N_B i) for xi-fixed lines; g [N_B][K].
void line_contract(const double* hf, const double* fe, int nb, int k, double* g) {
#if defined(__AVX512F__)
  line_contract_d<1>(hf, nullptr, fe, nb, k, g, nullptr);
#else
  line_contract_scalar(hf, fe, nb, k, g);
#endif
}

/// line_contract with hf and dhf at once: G into g, G' into dg.
void line_contract(const double* hf, const double* dhf, const double* fe, int nb, int k, double* g,
                   double* dg) {
#if defined(__AVX512F__)
  line_contract_d<2>(hf, dhf, fe, nb, k, g, dg);
#else
  line_contract_scalar(hf, fe, nb, k, g);
  line_contract_scalar(dhf, fe, nb, k, dg);
#endif
}

#if defined(__AVX512F__)
/// Points [p, p + 8 B) of a line, B <= 4 chunks of 8: out[c * stride + q] = Σ_m ht[m * rows + q]
/// g(c, m) with the B K sums in registers, so that their FMA chains over m overlap (a single
/// chunk's K chains wait on the FMA latency). Each sum runs over m in order, as one chunk would.
template <int K, int B>
void line_chunks(const double* ht, Eigen::Index rows, Eigen::Index len, Eigen::Index p,
                 const double* g, int nb, double* out, Eigen::Index stride) {
  __mmask8 mask[B];
  __m512d acc[B][K];
#pragma GCC unroll 4
  for (int b = 0; b < B; ++b) {
    mask[b] = tail_mask(len, p + 8 * b);
    const __m512d h = _mm512_maskz_loadu_pd(mask[b], ht + p + 8 * b);
#pragma GCC unroll 6
    for (int c = 0; c < K; ++c) acc[b][c] = _mm512_mul_pd(h, _mm512_set1_pd(g[c]));
  }
  for (int m = 1; m < nb; ++m) {
    __m512d gm[K];
#pragma GCC unroll 6
    for (int c = 0; c < K; ++c) gm[c] = _mm512_set1_pd(g[m * K + c]);
#pragma GCC unroll 4
    for (int b = 0; b < B; ++b) {
      const __m512d h = _mm512_maskz_loadu_pd(mask[b], ht + m * rows + p + 8 * b);
#pragma GCC unroll 6
      for (int c = 0; c < K; ++c) acc[b][c] = _mm512_fmadd_pd(h, gm[c], acc[b][c]);
    }
  }
#pragma GCC unroll 4
  for (int b = 0; b < B; ++b)
#pragma GCC unroll 6
    for (int c = 0; c < K; ++c)
      _mm512_mask_storeu_pd(out + c * stride + p + 8 * b, mask[b], acc[b][c]);
}

template <int K>
void line_points_k(const double* ht, Eigen::Index rows, Eigen::Index len, const double* g, int nb,
                   double* out, Eigen::Index stride) {
  constexpr Eigen::Index kMaxChunks = K > 3 ? 2 : 4;  // B K sums + K values of G in registers
  for (Eigen::Index p = 0; p < len;) {
    switch (std::min<Eigen::Index>((len - p + 7) / 8, kMaxChunks)) {
      case 4:
        line_chunks<K, 4>(ht, rows, len, p, g, nb, out, stride);
        p += 32;
        break;
      case 3:
        line_chunks<K, 3>(ht, rows, len, p, g, nb, out, stride);
        p += 24;
        break;
      case 2:
        line_chunks<K, 2>(ht, rows, len, p, g, nb, out, stride);
        p += 16;
        break;
      default:
        line_chunks<K, 1>(ht, rows, len, p, g, nb, out, stride);
        p += 8;
        break;
    }
  }
}

/// Points [p, p + 8 B) of a line of len points, B <= 2: x = Σ_m h_m G_m, along = Σ_m h_m' G_m,
/// across = Σ_m h_m G_m' (3 components each, as line_geometry) with the 9 B sums in registers;
/// h, dh: [N_B, len] row-major; g, dg: [N_B][3]. The sums of line_points.
template <int B>
void geometry_chunks(const double* h, const double* dh, Eigen::Index len, Eigen::Index p,
                     const double* g, const double* dg, int nb, double* x, Eigen::Index x_stride,
                     double* along, double* across, Eigen::Index t_stride) {
  __mmask8 mask[B];
  __m512d ax[B][3], al[B][3], ac[B][3];
#pragma GCC unroll 2
  for (int b = 0; b < B; ++b) {
    mask[b] = tail_mask(len, p + 8 * b);
    const __m512d hv = _mm512_maskz_loadu_pd(mask[b], h + p + 8 * b);
    const __m512d dv = _mm512_maskz_loadu_pd(mask[b], dh + p + 8 * b);
#pragma GCC unroll 3
    for (int c = 0; c < 3; ++c) {
      ax[b][c] = _mm512_mul_pd(hv, _mm512_set1_pd(g[c]));
      al[b][c] = _mm512_mul_pd(dv, _mm512_set1_pd(g[c]));
      ac[b][c] = _mm512_mul_pd(hv, _mm512_set1_pd(dg[c]));
    }
  }
  for (int m = 1; m < nb; ++m) {
    __m512d gm[3], dgm[3];
#pragma GCC unroll 3
    for (int c = 0; c < 3; ++c) {
      gm[c] = _mm512_set1_pd(g[3 * m + c]);
      dgm[c] = _mm512_set1_pd(dg[3 * m + c]);
    }
#pragma GCC unroll 2
    for (int b = 0; b < B; ++b) {
      const __m512d hv = _mm512_maskz_loadu_pd(mask[b], h + m * len + p + 8 * b);
      const __m512d dv = _mm512_maskz_loadu_pd(mask[b], dh + m * len + p + 8 * b);
#pragma GCC unroll 3
      for (int c = 0; c < 3; ++c) {
        ax[b][c] = _mm512_fmadd_pd(hv, gm[c], ax[b][c]);
        al[b][c] = _mm512_fmadd_pd(dv, gm[c], al[b][c]);
        ac[b][c] = _mm512_fmadd_pd(hv, dgm[c], ac[b][c]);
      }
    }
  }
#pragma GCC unroll 2
  for (int b = 0; b < B; ++b)
#pragma GCC unroll 3
    for (int c = 0; c < 3; ++c) {
      const Eigen::Index q = p + 8 * b;
      _mm512_mask_storeu_pd(x + c * x_stride + q, mask[b], ax[b][c]);
      _mm512_mask_storeu_pd(along + c * t_stride + q, mask[b], al[b][c]);
      _mm512_mask_storeu_pd(across + c * t_stride + q, mask[b], ac[b][c]);
    }
}
#endif

/// out[c * stride + p] = Σ_m ht[m * rows + p] g(c, m) for the points p in [0, len) of a line;
/// ht: a row-major [N_B, rows] table whose row m holds h_m at the line's points.
void line_points(const double* ht, Eigen::Index rows, Eigen::Index len, const double* g, int nb,
                 int k, double* out, Eigen::Index stride) {
#if defined(__AVX512F__)
  switch (k) {
    case 1:
      return line_points_k<1>(ht, rows, len, g, nb, out, stride);
    case 2:
      return line_points_k<2>(ht, rows, len, g, nb, out, stride);
    case 3:
      return line_points_k<3>(ht, rows, len, g, nb, out, stride);
    default:
      return line_points_k<6>(ht, rows, len, g, nb, out, stride);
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

/// x, the derivative along and the derivative across a line at its len points, from the line's
/// G (g) and G' (dg), [N_B][3], and its tables h, dh [N_B, len]: line_points of (h, g), (dh, g)
/// and (h, dg); component c of x at x[c * x_stride], of the derivatives at [c * t_stride].
void line_geometry(const double* h, const double* dh, Eigen::Index len, const double* g,
                   const double* dg, int nb, double* x, Eigen::Index x_stride, double* along,
                   double* across, Eigen::Index t_stride) {
#if defined(__AVX512F__)
  for (Eigen::Index p = 0; p < len;) {
    if (len - p > 8) {
      geometry_chunks<2>(h, dh, len, p, g, dg, nb, x, x_stride, along, across, t_stride);
      p += 16;
    } else {
      geometry_chunks<1>(h, dh, len, p, g, dg, nb, x, x_stride, along, across, t_stride);
      p += 8;
    }
  }
#else
  line_points(h, len, len, g, nb, 3, x, x_stride);
  line_points(dh, len, len, g, nb, 3, along, t_stride);
  line_points(h, len, len, dg, nb, 3, across, t_stride);
#endif
}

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

void transpose_nodes(const Eigen::Ref<const Eigen::MatrixXd>& field, int n_b,
                     Eigen::Ref<Eigen::MatrixXd> out) {
  const Eigen::Index nn = Eigen::Index{n_b} * n_b;
  for (Eigen::Index e = 0; e < field.cols() / nn; ++e)
    for (int j = 0; j < n_b; ++j)
      for (int i = 0; i < n_b; ++i) out.col(e * nn + j + n_b * i) = field.col(e * nn + i + n_b * j);
}

namespace {

Soa3 soa(const RowMatrix& m, Eigen::Index offset = 0) {
  return {{m.row(0).data() + offset, m.row(1).data() + offset, m.row(2).data() + offset}};
}

}  // namespace

QuadratureTables::QuadratureTables(const geometry::SurfaceMesh& mesh, const BieOptions& options)
    : mesh_(&mesh), options_(options), regular_(mesh, regular_order(mesh, options)) {
  const int nb = mesh.n_b(), nn = nb * nb;
  if (nb > kMaxNb) throw std::invalid_argument("QuadratureTables: N_B > " + std::to_string(kMaxNb));
  const spectral::LagrangeBasis basis(mesh.gll().nodes);
  std::vector<Rule2D> rules;
  offset_.assign(1, 0);
  line_offset_.assign(1, 0);
  for (int j = 0; j < nb; ++j)
    for (int i = 0; i < nb; ++i) {
      const double xi = mesh.gll().nodes(i), eta = mesh.gll().nodes(j);
      rules.push_back(options.singular_radial > 0 && options.singular_angular > 0
                          ? duffy_rule(xi, eta, options.singular_radial, options.singular_angular,
                                       options.singular_grading)
                          : sized_duffy_rule(xi, eta, nb));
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
      for (Eigen::Index p = l.begin; p < l.end; ++p)
        varying(r0 + p) = l.eta_fixed ? r.xi(p) : r.eta(p);
      lines_.push_back({l.eta_fixed, r0 + l.begin, r0 + l.end});
    }
  }
  line_h_ = basis.interpolation_matrix(fixed);
  line_dh_ = basis.derivative_matrix(fixed);
  point_h_t_ = basis.interpolation_matrix(varying);
  const RowMatrix point_dh = basis.derivative_matrix(varying);
  line_point_h_.resize(nb * rows);
  line_point_dh_.resize(nb * rows);
  for (const RuleLine& l : lines_) {
    const Eigen::Index n = l.end - l.begin;
    double* h = line_point_h_.data() + nb * l.begin;
    double* dh = line_point_dh_.data() + nb * l.begin;
    for (int m = 0; m < nb; ++m)
      for (Eigen::Index p = 0; p < n; ++p) {
        h[m * n + p] = point_h_t_(l.begin + p, m);
        dh[m * n + p] = point_dh(l.begin + p, m);
      }
  }
  regular_h_ = regular_.interpolation();
  for (int c = 0; c < nn; ++c) max_rule_ = std::max(max_rule_, duffy_size(c));
}

void QuadratureTables::interpolate(int c, const double* fe, const double* fe_t, int k, double* out,
                                   Eigen::Index stride) const {
  const int nb = mesh_->n_b();
  if (k != 1 && k != 2 && k != 3 && k != kMaxK)
    throw std::invalid_argument("QuadratureTables::interpolate: k must be 1, 2, 3 or 6");
  const Eigen::Index r0 = duffy_offset(c);
  double g[kMaxNb * kMaxK];
  for (size_t l = line_offset_[static_cast<size_t>(c)];
       l < line_offset_[static_cast<size_t>(c) + 1]; ++l) {
    const RuleLine& line = lines_[l];
    line_contract(line_h_.row(static_cast<Eigen::Index>(l)).data(), line.eta_fixed ? fe : fe_t, nb,
                  k, g);
    const Eigen::Index len = line.end - line.begin;
    line_points(line_point_h_.data() + nb * line.begin, len, len, g, nb, k, out + (line.begin - r0),
                stride);
  }
}

void QuadratureTables::interpolate_geometry(int c, const double* xe, const double* xe_t, double* x,
                                            Eigen::Index x_stride, double* tangents,
                                            Eigen::Index t_stride) const {
  const int nb = mesh_->n_b();
  const Eigen::Index r0 = duffy_offset(c);
  double g[kMaxNb * kMaxK], dg[kMaxNb * kMaxK];  // K = 3 used; sized as line_contract's bound
  for (size_t l = line_offset_[static_cast<size_t>(c)];
       l < line_offset_[static_cast<size_t>(c) + 1]; ++l) {
    const RuleLine& line = lines_[l];
    const Eigen::Index li = static_cast<Eigen::Index>(l), len = line.end - line.begin;
    line_contract(line_h_.row(li).data(), line_dh_.row(li).data(), line.eta_fixed ? xe : xe_t, nb,
                  3, g, dg);
    // along the line: d/d(varying) = h'(varying)·G; across: d/d(fixed) = h(varying)·G'
    double* t = tangents + (line.begin - r0);
    double* along = t + (line.eta_fixed ? 0 : 3) * t_stride;
    double* across = t + (line.eta_fixed ? 3 : 0) * t_stride;
    line_geometry(line_point_h_.data() + nb * line.begin, line_point_dh_.data() + nb * line.begin,
                  len, g, dg, nb, x + (line.begin - r0), x_stride, along, across, t_stride);
  }
}

void QuadratureTables::contract(int c, const double* s, Eigen::Index stride, double* out) const {
  const int nb = mesh_->n_b(), nn = nb * nb;
  const Eigen::Index r0 = duffy_offset(c);
  for (size_t l = line_offset_[static_cast<size_t>(c)];
       l < line_offset_[static_cast<size_t>(c) + 1]; ++l) {
    const RuleLine& line = lines_[l];
    // G(k, m) = Σ_p s_k(p) h_m(varying_p) over the line's points
    double g[6][kMaxNb] = {};
    for (Eigen::Index p = line.begin; p < line.end; ++p) {
      const double* h = point_h_t_.row(p).data();
      for (int k = 0; k < 6; ++k) {
        const double sk = s[k * stride + (p - r0)];
#pragma omp simd
        for (int m = 0; m < nb; ++m) g[k][m] += sk * h[m];
      }
    }
    // out(k, node) += G(k, varying index) h(fixed index): node m + N_B f (η fixed) or f + N_B m
    const double* hf = line_h_.row(static_cast<Eigen::Index>(l)).data();
    for (int k = 0; k < 6; ++k) {
      double* o = out + k * nn;
      if (line.eta_fixed) {
        for (int f = 0; f < nb; ++f) {
          const double w = hf[f];
#pragma omp simd
          for (int m = 0; m < nb; ++m) o[m + nb * f] += w * g[k][m];
        }
      } else {
        for (int m = 0; m < nb; ++m) {
          const double w = g[k][m];
#pragma omp simd
          for (int f = 0; f < nb; ++f) o[f + nb * m] += w * hf[f];
        }
      }
    }
  }
}

LayerPotentials::LayerPotentials(const QuadratureTables& tables, const Symmetry* symmetry)
    : tables_(&tables),
      symmetry_(symmetry && !symmetry->trivial() ? symmetry : nullptr),
      n_elements_(tables.mesh().n_elements()),
      per_element_(tables.regular_per_element()) {
  if (symmetry_ && symmetry_->n_nodes() != tables.mesh().n_nodes())
    throw std::invalid_argument("LayerPotentials: the symmetry is of another mesh");
  if (symmetry_) {
    targets_ = symmetry_->representatives();
  } else {
    targets_.resize(static_cast<size_t>(tables.mesh().n_nodes()));
    for (int k = 0; k < tables.mesh().n_nodes(); ++k) targets_[static_cast<size_t>(k)] = k;
  }
}

LayerPotentials::LayerPotentials(const QuadratureTables& tables, const Eigen::Matrix3Xd& x,
                                 bool store_duffy_geometry, const NearField* near)
    : LayerPotentials(tables, nullptr) {
  reset(x, store_duffy_geometry, near);
}

RowMatrix& LayerPotentials::thread_buffer(int rows) const {
  RowMatrix& b = thread_buf_[static_cast<size_t>(omp_get_thread_num())];
  if (b.rows() < rows || b.cols() < tables_->max_duffy_size())
    b.resize(rows, tables_->max_duffy_size());
  return b;
}

void LayerPotentials::reset(const Eigen::Matrix3Xd& x, bool store_duffy_geometry,
                            const NearField* near) {
  const geometry::SurfaceMesh& mesh = tables_->mesh();
  if (x.cols() != mesh.n_nodes())
    throw std::invalid_argument("LayerPotentials: x must have one column per node");
  x_ = &x;
  const geometry::SurfaceQuadrature& reg = tables_->regular();
  const Eigen::Index nq = reg.n_points();
  // Regular points: n dS = (t1 x t2) w, dS = |t1 x t2| w.
  if (t1_.cols() != nq) {
    t1_.resize(3, nq);
    t2_.resize(3, nq);
    xq_.resize(3, nq);
    mq_.resize(3, nq);
    wq_.resize(nq);
    x_t_.resize(3, x.cols());
  }
  reg.d_xi_into(x, t1_);
  reg.d_eta_into(x, t2_);
  reg.values_into(x, xq_);
  const Eigen::VectorXd& pw = reg.parametric_weights();
  for (Eigen::Index q = 0; q < nq; ++q) {
    const Eigen::Vector3d c = Eigen::Vector3d(t1_.col(q)).cross(Eigen::Vector3d(t2_.col(q)));
    wq_(q) = c.norm() * pw(q);
    for (int k = 0; k < 3; ++k) mq_(k, q) = c(k) * pw(q);
  }
  transpose_nodes(x, mesh.n_b(), x_t_);
  const size_t threads = static_cast<size_t>(omp_get_max_threads());
  if (thread_buf_.size() < threads) thread_buf_.resize(threads);
  if (near) {
    const int nn = mesh.nodes_per_element();
    const auto foreign = [&](const NearPair& p) {
      return p.element < 0 || p.element >= n_elements_ || p.centre < 0 || p.centre >= nn;
    };
    if (near->pair_begin.size() != targets_.size() + 1 ||
        near->pair_begin.back() != static_cast<int>(near->pairs.size()) ||
        std::any_of(near->pairs.begin(), near->pairs.end(), foreign))
      throw std::invalid_argument(
          "LayerPotentials: the near field is of another mesh or target set");
    near_ = *near;
  } else {
    classify_targets();
  }
  index_instances();
  stored_ = store_duffy_geometry;
  if (!stored_) return;
  // Compact storage of the instances in use.
  Eigen::Index columns = 0;
  for (const int task : used_instances_) {
    inst_store_[static_cast<size_t>(task)] = columns;
    columns += tables_->duffy_size(task / n_elements_);
  }
  if (xd_.cols() < columns) xd_.resize(7, columns + columns / 4);
  const Eigen::Index stride = xd_.cols();
  const int n_used = static_cast<int>(used_instances_.size());
#pragma omp parallel
  {
    RowMatrix& buf = thread_buffer(6);  // the tangents
#pragma omp for schedule(dynamic, 8)
    for (int k = 0; k < n_used; ++k) {
      const int task = used_instances_[static_cast<size_t>(k)];
      duffy_geometry(task / n_elements_, task % n_elements_,
                     xd_.data() + inst_store_[static_cast<size_t>(task)], stride, buf.data(),
                     buf.cols());
    }
  }
}

void LayerPotentials::duffy_geometry(int c, int e, double* out, Eigen::Index stride,
                                     double* scratch, Eigen::Index scratch_stride) const {
  const int nn = tables_->mesh().nodes_per_element();
  tables_->interpolate_geometry(c, x_->col(Eigen::Index{e} * nn).data(),
                                x_t_.col(Eigen::Index{e} * nn).data(), out, stride, scratch,
                                scratch_stride);
  const Eigen::Index n = tables_->duffy_size(c);
  const double* w = tables_->duffy_weights().data() + tables_->duffy_offset(c);
  double* b = out;
  const double* t = scratch;
  const Eigen::Index s = stride, ts = scratch_stride;
#pragma omp simd
  for (Eigen::Index q = 0; q < n; ++q) {  // n dS = (x_xi × x_eta) w, dS = |x_xi × x_eta| w
    const double ax = t[q], ay = t[ts + q], az = t[2 * ts + q];
    const double bx = t[3 * ts + q], by = t[4 * ts + q], bz = t[5 * ts + q];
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
  inst_store_.assign(static_cast<size_t>(ni), -1);
  pair_target_.resize(near_.pairs.size());
  for (size_t t = 0; t + 1 < near_.pair_begin.size(); ++t)
    for (int k = near_.pair_begin[t]; k < near_.pair_begin[t + 1]; ++k)
      pair_target_[static_cast<size_t>(k)] = static_cast<int>(t);
  for (const NearPair& p : near_.pairs)
    ++inst_begin_[static_cast<size_t>(p.centre * n_elements_ + p.element) + 1];
  used_instances_.clear();
  for (int i = 0; i < ni; ++i) {
    if (inst_begin_[static_cast<size_t>(i) + 1] > 0) used_instances_.push_back(i);
    inst_begin_[static_cast<size_t>(i) + 1] += inst_begin_[static_cast<size_t>(i)];
  }
  inst_fill_.assign(inst_begin_.begin(), inst_begin_.end() - 1);
  inst_pairs_.resize(near_.pairs.size());
  for (size_t k = 0; k < near_.pairs.size(); ++k) {
    const NearPair& p = near_.pairs[k];
    inst_pairs_[static_cast<size_t>(
        inst_fill_[static_cast<size_t>(p.centre * n_elements_ + p.element)]++)] =
        static_cast<int>(k);
  }
}

void LayerPotentials::classify_targets() {
  const geometry::SurfaceMesh& mesh = tables_->mesh();
  const Eigen::Matrix3Xd& x = *x_;
  const int nn = mesh.nodes_per_element(), n = n_targets();
  Eigen::Matrix3Xd centroid(3, n_elements_);               // element centroids
  Eigen::VectorXd radius(n_elements_), size(n_elements_);  // max node distance from it; sqrt(area)
  for (int e = 0; e < n_elements_; ++e) {
    centroid.col(e) = x.middleCols(e * nn, nn).rowwise().mean();
    radius(e) = (x.middleCols(e * nn, nn).colwise() - centroid.col(e)).colwise().norm().maxCoeff();
    size(e) = std::sqrt(wq_.segment(e * per_element_, per_element_).sum());
  }
  const double near = tables_->options().near_distance;
  classify_buf_.resize(static_cast<size_t>(n));
#pragma omp parallel for schedule(static)
  for (int t = 0; t < n; ++t) {
    std::vector<NearPair>& pairs = classify_buf_[static_cast<size_t>(t)];
    pairs.clear();
    const Eigen::Vector3d x0 = x.col(targets_[static_cast<size_t>(t)]);
    for (int e = 0; e < n_elements_; ++e) {
      const double reach = near * size(e);
      if ((x0 - centroid.col(e)).norm() - radius(e) > reach) continue;
      Eigen::Index c = 0;
      const double d =
          (x.middleCols(e * nn, nn).colwise() - x0).colwise().squaredNorm().minCoeff(&c);
      if (std::sqrt(d) < reach) pairs.push_back({e, static_cast<int>(c)});
    }
  }
  near_.pair_begin.assign(1, 0);
  near_.pairs.clear();
  for (const auto& p : classify_buf_) {
    near_.pairs.insert(near_.pairs.end(), p.begin(), p.end());
    near_.pair_begin.push_back(static_cast<int>(near_.pairs.size()));
  }
}

std::vector<NearPair> LayerPotentials::near_pairs(int t) const {
  return {near_.pairs.begin() + near_.pair_begin[static_cast<size_t>(t)],
          near_.pairs.begin() + near_.pair_begin[static_cast<size_t>(t) + 1]};
}

namespace {

/// The D densities' rows of a stacked field at the points of one Duffy rule: density d's component
/// k in row first + 3 d + k of buf.
template <int D>
void density_rows(const RowMatrix& buf, int first, Soa3 (&out)[D]) {
  for (int d = 0; d < D; ++d)
    out[d] = {{buf.row(first + 3 * d).data(), buf.row(first + 3 * d + 1).data(),
               buf.row(first + 3 * d + 2).data()}};
}

}  // namespace

template <int D>
const double* LayerPotentials::stack(const Eigen::Matrix3Xd* const (&f)[D],
                                     const double*& transposed) const {
  // One density is interpolated from itself; two as one [6, N] field, whose line contractions
  // and point sums are those of each density's own (QuadratureTables::interpolate).
  const int nb = tables_->mesh().n_b();
  if constexpr (D == 1) {
    if (field_t_.cols() != f[0]->cols()) field_t_.resize(3, f[0]->cols());
    transpose_nodes(*f[0], nb, field_t_);
    transposed = field_t_.data();
    return f[0]->data();
  } else {
    const Eigen::Index n = f[0]->cols();
    if (stacked_.cols() != n) {
      stacked_.resize(3 * D, n);
      stacked_t_.resize(3 * D, n);
    }
    for (int d = 0; d < D; ++d) stacked_.middleRows(3 * d, 3) = *f[d];
    transpose_nodes(stacked_, nb, stacked_t_);
    transposed = stacked_t_.data();
    return stacked_.data();
  }
}

template <int D>
void LayerPotentials::single_layers(const Eigen::Matrix3Xd* const (&f)[D],
                                    Eigen::Ref<Eigen::Matrix3Xd>* const (&out)[D]) const {
  const Eigen::Index nq = tables_->regular().n_points();
  for (int d = 0; d < D; ++d) {
    RowMatrix& q = field_q_[static_cast<size_t>(d)];
    if (q.cols() != nq) q.resize(3, nq);
    tables_->regular().values_into(*f[d], q);
    for (int k = 0; k < 3; ++k) q.row(k) = q.row(k).cwiseProduct(wq_.transpose());
  }
  const int nn = tables_->mesh().nodes_per_element(), n = n_targets();
  const Eigen::Index npairs = static_cast<Eigen::Index>(near_.pairs.size());
  for (int d = 0; d < D; ++d)
    if (near_sum_[static_cast<size_t>(d)].cols() < npairs)
      near_sum_[static_cast<size_t>(d)].resize(3, npairs + npairs / 4);
  const double* fe_t = nullptr;
  const double* fe = stack<D>(f, fe_t);
  const Eigen::Index stride = xd_.cols(), element_block = Eigen::Index{3 * D} * nn;
  const int n_used = static_cast<int>(used_instances_.size());
#pragma omp parallel
  {
    // x, n dS, dS (rows 0-6), the tangents (7-12, scratch of duffy_geometry), then Δf dS of each
    // density (7 .. 7 + 3D)
    RowMatrix& buf = thread_buffer(7 + std::max(6, 3 * D));
    const Eigen::Index len = buf.cols();
#pragma omp for schedule(dynamic, 8)
    for (int k = 0; k < n_used; ++k) {
      const int task = used_instances_[static_cast<size_t>(k)];
      const int c = task / n_elements_, e = task % n_elements_;
      const Eigen::Index m = tables_->duffy_size(c);
      Soa3 xs{};
      const double* ds = nullptr;
      if (stored_) {
        const double* xd = xd_.data() + inst_store_[static_cast<size_t>(task)];
        xs = {{xd, xd + stride, xd + 2 * stride}};
        ds = xd + 6 * stride;
      } else {
        duffy_geometry(c, e, buf.data(), len, buf.row(7).data(), len);
        xs = soa(buf, 0);
        ds = buf.row(6).data();
      }
      tables_->interpolate(c, fe + e * element_block, fe_t + e * element_block, 3 * D,
                           buf.row(7).data(), len);
      for (int r = 7; r < 7 + 3 * D; ++r) {
        double* g = buf.row(r).data();
#pragma omp simd
        for (Eigen::Index q = 0; q < m; ++q) g[q] *= ds[q];
      }
      Soa3 gs[D];
      density_rows<D>(buf, 7, gs);
      for (int j = inst_begin_[static_cast<size_t>(task)];
           j < inst_begin_[static_cast<size_t>(task) + 1]; ++j) {
        const int pk = inst_pairs_[static_cast<size_t>(j)];
        Eigen::Vector3d sums[D];
        stokeslet_sums<D>(
            xs, gs, m,
            x_->col(targets_[static_cast<size_t>(pair_target_[static_cast<size_t>(pk)])]), sums);
        for (int d = 0; d < D; ++d) near_sum_[static_cast<size_t>(d)].col(pk) = sums[d];
      }
    }
  }
#pragma omp parallel for schedule(static)
  for (int t = 0; t < n; ++t) {
    const Eigen::Vector3d x0 = x_->col(targets_[static_cast<size_t>(t)]);
    Eigen::Vector3d acc[D];
    for (int d = 0; d < D; ++d) acc[d].setZero();
    // The far elements: those without a pair (the pairs of t are sorted by element).
    int k = near_.pair_begin[static_cast<size_t>(t)];
    const int kend = near_.pair_begin[static_cast<size_t>(t) + 1];
    for (int e = 0; e < n_elements_; ++e) {
      if (k < kend && near_.pairs[static_cast<size_t>(k)].element == e) {
        ++k;
        continue;
      }
      const Eigen::Index q0 = Eigen::Index{e} * per_element_;
      Soa3 gs[D];
      for (int d = 0; d < D; ++d) gs[d] = soa(field_q_[static_cast<size_t>(d)], q0);
      Eigen::Vector3d sums[D];
      stokeslet_sums<D>(soa(xq_, q0), gs, per_element_, x0, sums);
      for (int d = 0; d < D; ++d) acc[d] += sums[d];
    }
    for (int j = near_.pair_begin[static_cast<size_t>(t)];
         j < near_.pair_begin[static_cast<size_t>(t) + 1]; ++j)
      for (int d = 0; d < D; ++d) acc[d] += near_sum_[static_cast<size_t>(d)].col(j);
    for (int d = 0; d < D; ++d) out[d]->col(t) = acc[d];
  }
}

template <int D>
void LayerPotentials::double_layers(const Eigen::Matrix3Xd* const (&u)[D],
                                    Eigen::Ref<Eigen::Matrix3Xd>* const (&out)[D]) const {
  if (!stored_) throw std::logic_error("LayerPotentials::double_layer needs stored Duffy geometry");
  const Eigen::Index nq = tables_->regular().n_points();
  for (int d = 0; d < D; ++d) {
    RowMatrix& q = field_q_[static_cast<size_t>(d)];
    if (q.cols() != nq) q.resize(3, nq);
    tables_->regular().values_into(*u[d], q);
    density_flux_[static_cast<size_t>(d)] = regular_flux(q);
  }
  const int nn = tables_->mesh().nodes_per_element(), n = n_targets();
  const Eigen::Index npairs = static_cast<Eigen::Index>(near_.pairs.size());
  for (int d = 0; d < D; ++d)
    if (near_sum_[static_cast<size_t>(d)].cols() < npairs)
      near_sum_[static_cast<size_t>(d)].resize(3, npairs + npairs / 4);
  const double* ue_t = nullptr;
  const double* ue = stack<D>(u, ue_t);
  const Eigen::Index stride = xd_.cols(), element_block = Eigen::Index{3 * D} * nn;
  const int n_used = static_cast<int>(used_instances_.size());
#pragma omp parallel
  {
    RowMatrix& buf = thread_buffer(3 * D);  // the densities at the rule points
    const Eigen::Index len = buf.cols();
#pragma omp for schedule(dynamic, 8)
    for (int k = 0; k < n_used; ++k) {
      const int task = used_instances_[static_cast<size_t>(k)];
      const int c = task / n_elements_, e = task % n_elements_;
      const Eigen::Index m = tables_->duffy_size(c);
      tables_->interpolate(c, ue + e * element_block, ue_t + e * element_block, 3 * D, buf.data(),
                           len);
      const double* xd = xd_.data() + inst_store_[static_cast<size_t>(task)];
      const Soa3 xs{{xd, xd + stride, xd + 2 * stride}},
          ms{{xd + 3 * stride, xd + 4 * stride, xd + 5 * stride}};
      Soa3 us[D];
      density_rows<D>(buf, 0, us);
      for (int j = inst_begin_[static_cast<size_t>(task)];
           j < inst_begin_[static_cast<size_t>(task) + 1]; ++j) {
        const int pk = inst_pairs_[static_cast<size_t>(j)];
        const int node = targets_[static_cast<size_t>(pair_target_[static_cast<size_t>(pk)])];
        Eigen::Vector3d u0[D], sums[D];
        for (int d = 0; d < D; ++d) u0[d] = u[d]->col(node);
        stresslet_sums<D>(xs, ms, us, m, x_->col(node), u0, sums);
        for (int d = 0; d < D; ++d) near_sum_[static_cast<size_t>(d)].col(pk) = sums[d];
      }
    }
  }
#pragma omp parallel for schedule(static)
  for (int t = 0; t < n; ++t) {
    const int node = targets_[static_cast<size_t>(t)];
    const Eigen::Vector3d x0 = x_->col(node);
    Eigen::Vector3d u0[D], acc[D];
    for (int d = 0; d < D; ++d) {
      u0[d] = u[d]->col(node);
      acc[d].setZero();
    }
    int k = near_.pair_begin[static_cast<size_t>(t)];
    const int kend = near_.pair_begin[static_cast<size_t>(t) + 1];
    for (int e = 0; e < n_elements_; ++e) {  // the far elements, as in single_layers
      if (k < kend && near_.pairs[static_cast<size_t>(k)].element == e) {
        ++k;
        continue;
      }
      const Eigen::Index q0 = Eigen::Index{e} * per_element_;
      Soa3 us[D];
      for (int d = 0; d < D; ++d) us[d] = soa(field_q_[static_cast<size_t>(d)], q0);
      Eigen::Vector3d sums[D];
      stresslet_sums<D>(soa(xq_, q0), soa(mq_, q0), us, per_element_, x0, u0, sums);
      for (int d = 0; d < D; ++d) acc[d] += sums[d];
    }
    for (int j = near_.pair_begin[static_cast<size_t>(t)];
         j < near_.pair_begin[static_cast<size_t>(t) + 1]; ++j)
      for (int d = 0; d < D; ++d) acc[d] += near_sum_[static_cast<size_t>(d)].col(j);
    // PV∮ u·T·n dS = ∮ (u - u0)·T·n dS + u0 · PV∮ T·n dS, PV∮ T·n dS = -4π I [Pozrikidis1992
    // eq. 2.3.19]
    for (int d = 0; d < D; ++d) out[d]->col(t) = acc[d] - 4.0 * std::numbers::pi * u0[d];
  }
}

void LayerPotentials::single_layer(const Eigen::Matrix3Xd& f,
                                   Eigen::Ref<Eigen::Matrix3Xd> out) const {
  const Eigen::Matrix3Xd* const fs[1] = {&f};
  Eigen::Ref<Eigen::Matrix3Xd>* const outs[1] = {&out};
  single_layers<1>(fs, outs);
}

Eigen::Matrix3Xd LayerPotentials::single_layer(const Eigen::Matrix3Xd& f) const {
  Eigen::Matrix3Xd out(3, n_targets());
  single_layer(f, out);
  return out;
}

void LayerPotentials::single_layer_pair(const Eigen::Matrix3Xd& f, const Eigen::Matrix3Xd& g,
                                        Eigen::Ref<Eigen::Matrix3Xd> out_f,
                                        Eigen::Ref<Eigen::Matrix3Xd> out_g) const {
  const Eigen::Matrix3Xd* const fs[2] = {&f, &g};
  Eigen::Ref<Eigen::Matrix3Xd>* const outs[2] = {&out_f, &out_g};
  single_layers<2>(fs, outs);
}

void LayerPotentials::double_layer(const Eigen::Matrix3Xd& u,
                                   Eigen::Ref<Eigen::Matrix3Xd> out) const {
  const Eigen::Matrix3Xd* const us[1] = {&u};
  Eigen::Ref<Eigen::Matrix3Xd>* const outs[1] = {&out};
  double_layers<1>(us, outs);
}

Eigen::Matrix3Xd LayerPotentials::double_layer(const Eigen::Matrix3Xd& u) const {
  Eigen::Matrix3Xd out(3, n_targets());
  double_layer(u, out);
  return out;
}

void LayerPotentials::double_layer_pair(const Eigen::Matrix3Xd& u, const Eigen::Matrix3Xd& v,
                                        Eigen::Ref<Eigen::Matrix3Xd> out_u,
                                        Eigen::Ref<Eigen::Matrix3Xd> out_v) const {
  const Eigen::Matrix3Xd* const us[2] = {&u, &v};
  Eigen::Ref<Eigen::Matrix3Xd>* const outs[2] = {&out_u, &out_v};
  double_layers<2>(us, outs);
}

namespace {

/// s r r^T as 6 components (xx xy xz yy yz zz, component a at k6[a * stride + p]) of the double
/// layer's kernel at points p in [0, n): u·T·m = Σ_j s r_i r_j u_j with s = -6 (r·m)/|r|^5
/// (kernels.hpp, stresslet_sum); x, m point fields with component rows `xs` apart.
inline void stresslet_kernels(const double* __restrict x, const double* __restrict m,
                              Eigen::Index xs, Eigen::Index n, const Eigen::Vector3d& x0,
                              double* __restrict k6, Eigen::Index stride) {
  const double x0x = x0(0), x0y = x0(1), x0z = x0(2);
#pragma omp simd
  for (Eigen::Index p = 0; p < n; ++p) {
    const double rx = x[p] - x0x, ry = x[xs + p] - x0y, rz = x[2 * xs + p] - x0z;
    const double r2 = rx * rx + ry * ry + rz * rz;
    const double sc =
        -6.0 * (rx * m[p] + ry * m[xs + p] + rz * m[2 * xs + p]) / (r2 * r2 * std::sqrt(r2));
    k6[p] = sc * rx * rx;
    k6[stride + p] = sc * rx * ry;
    k6[2 * stride + p] = sc * rx * rz;
    k6[3 * stride + p] = sc * ry * ry;
    k6[4 * stride + p] = sc * ry * rz;
    k6[5 * stride + p] = sc * rz * rz;
  }
}

constexpr int kSym[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};  // (a, b) -> symmetric component

}  // namespace

void LayerPotentials::assemble_double_layer_transposed(Eigen::Ref<Eigen::MatrixXd> Dt) const {
  if (!stored_)
    throw std::logic_error("LayerPotentials::assemble_double_layer needs stored Duffy geometry");
  const geometry::SurfaceMesh& mesh = tables_->mesh();
  const int nb = mesh.n_b(), nn = nb * nb, n = n_targets(),
            mq = tables_->regular().points_per_direction();
  if (Dt.rows() != 3 * n || Dt.cols() != 3 * n)
    throw std::invalid_argument("assemble_double_layer: D must be [3T, 3T]");
  const RowMatrix& H = tables_->regular_interpolation();  // [M, N_B]
  const Eigen::Index stride = xd_.cols(), nq = xq_.cols();
  const std::vector<int>* rep_of = symmetry_ ? &symmetry_->representative_of() : nullptr;
  const Eigen::Matrix3Xd* factor = symmetry_ ? &symmetry_->factors() : nullptr;
#pragma omp parallel
  {
    RowMatrix& buf = thread_buffer(6);  // the kernel at the points of one Duffy rule
    const Eigen::Index len = buf.cols();
    Eigen::MatrixXd strip(3 * n, 3);  // rows 3t..3t+2 of D, transposed: columns 3t..3t+2 of D^T
    // C: the element's nodal 3x3 blocks, component-major [6][N_B^2]; G: the xi-contracted
    // regular kernel [6][M][N_B]; K: the regular kernel [6][M^2].
    std::vector<double> C(static_cast<size_t>(6 * nn)), G(static_cast<size_t>(6 * nb * mq));
    std::vector<double> K(static_cast<size_t>(6 * per_element_));
#pragma omp for schedule(static)
    for (int t = 0; t < n; ++t) {
      const int node_t = targets_[static_cast<size_t>(t)];
      const Eigen::Vector3d x0 = x_->col(node_t);
      strip.setZero();
      double bsum[6] = {0, 0, 0, 0, 0, 0};
      int k = near_.pair_begin[static_cast<size_t>(t)];
      const int kend = near_.pair_begin[static_cast<size_t>(t) + 1];
      for (int e = 0; e < n_elements_; ++e) {
        std::fill(C.begin(), C.end(), 0.0);
        if (k < kend && near_.pairs[static_cast<size_t>(k)].element == e) {
          const int c = near_.pairs[static_cast<size_t>(k)].centre;
          ++k;
          const double* xd = xd_.data() + inst_store_[static_cast<size_t>(c * n_elements_ + e)];
          const Eigen::Index m = tables_->duffy_size(c);
          stresslet_kernels(xd, xd + 3 * stride, stride, m, x0, buf.data(), len);
          for (int a = 0; a < 6; ++a) bsum[a] += buf.row(a).head(m).sum();
          tables_->contract(c, buf.data(), len, C.data());
        } else {
          const Eigen::Index q0 = Eigen::Index{e} * per_element_;
          stresslet_kernels(xq_.data() + q0, mq_.data() + q0, nq, per_element_, x0, K.data(),
                            per_element_);
          for (int a = 0; a < 6; ++a)
            for (int q = 0; q < per_element_; ++q)
              bsum[a] += K[static_cast<size_t>(a * per_element_ + q)];
          // C(a, i + N_B j) = Σ_{p, q} K(a, p + M q) H(p, i) H(q, j): along xi, then along eta.
          std::fill(G.begin(), G.end(), 0.0);
          for (int a = 0; a < 6; ++a)
            for (int q = 0; q < mq; ++q) {
              double* g = G.data() + (a * mq + q) * nb;
              for (int p = 0; p < mq; ++p) {
                const double kv = K[static_cast<size_t>(a * per_element_ + p + mq * q)];
                const double* h = H.row(p).data();
#pragma omp simd
                for (int i = 0; i < nb; ++i) g[i] += kv * h[i];
              }
            }
          for (int a = 0; a < 6; ++a)
            for (int q = 0; q < mq; ++q) {
              const double* g = G.data() + (a * mq + q) * nb;
              const double* hq = H.row(q).data();
              for (int j = 0; j < nb; ++j) {
                const double w = hq[j];
                double* c = C.data() + a * nn + nb * j;
#pragma omp simd
                for (int i = 0; i < nb; ++i) c[i] += w * g[i];
              }
            }
        }
        // Fold node p of e onto its representative's reduced value: u_p = c_p ∘ v_r.
        for (int local = 0; local < nn; ++local) {
          const int p = e * nn + local;
          const int r = rep_of ? (*rep_of)[static_cast<size_t>(p)] : p;
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
              strip(3 * r + b, a) += C[static_cast<size_t>(kSym[a][b] * nn + local)] *
                                     (factor ? (*factor)(b, p) : 1.0);
        }
      }
      // -(Σ kernel) u0 - 4π u0, u0 = c_t ∘ v_t (target t is its own representative)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          strip(3 * t + b, a) -= (bsum[kSym[a][b]] + (a == b ? 4.0 * std::numbers::pi : 0.0)) *
                                 (factor ? (*factor)(b, node_t) : 1.0);
      Dt.middleCols(3 * Eigen::Index{t}, 3) = strip;
    }
  }
}

void LayerPotentials::assemble_double_layer(Eigen::Ref<Eigen::MatrixXd> D) const {
  assemble_double_layer_transposed(D);
  D.transposeInPlace();
}

void LayerPotentials::flux_weights(Eigen::Ref<Eigen::Matrix3Xd> w) const {
  const geometry::SurfaceMesh& mesh = tables_->mesh();
  const int nb = mesh.n_b(), nn = nb * nb, mq = tables_->regular().points_per_direction();
  const RowMatrix& H = tables_->regular_interpolation();
  w.setZero();
  for (int e = 0; e < n_elements_; ++e)
    for (int local = 0; local < nn; ++local) {
      const int i = local % nb, j = local / nb, p = e * nn + local;
      Eigen::Vector3d acc = Eigen::Vector3d::Zero();
      for (int q = 0; q < mq; ++q)
        for (int a = 0; a < mq; ++a)
          acc += (H(a, i) * H(q, j)) * mq_.col(Eigen::Index{e} * per_element_ + a + mq * q);
      const int r = symmetry_ ? symmetry_->representative_of()[static_cast<size_t>(p)] : p;
      w.col(r) += symmetry_ ? Eigen::Vector3d(symmetry_->factors().col(p).cwiseProduct(acc)) : acc;
    }
}

double LayerPotentials::normal_flux(const Eigen::Matrix3Xd& u) const {
  const Eigen::Index nq = tables_->regular().n_points();
  RowMatrix& q = field_q_[0];
  if (q.cols() != nq) q.resize(3, nq);
  tables_->regular().values_into(u, q);
  return regular_flux(q);
}

}  // namespace vekta::stokes
