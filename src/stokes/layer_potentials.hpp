#pragma once
// Single- and double-layer Stokes potentials on a closed spectral surface, evaluated at the
// basis nodes (GLL collocation) or at the representatives of a mirror symmetry. For a target
// x0 (node t) and element e, the integral over e is
//   - a Duffy rule about the node c of e nearest to x0 if |x0 - x_c| < near_distance h_e
//     (c is x0 itself, or a coincident copy, when x0 lies on e: the singular self element);
//   - the regular Gauss-Legendre rule otherwise (the far field, an N-body sum).
// The Duffy rules depend only on the node c within its element, so their interpolation weights
// are precomputed once per (N_B, rule) and applied per geometry line by line (QuadratureTables).
//
// Layouts: surface fields [k, N] as SurfaceMesh; point clouds are row-major [3, P] so that
// each component is contiguous (structure of arrays). Results are at the targets, [3, T].
#include <Eigen/Core>
#include <array>
#include <vector>

#include "geometry/surface_mesh.hpp"
#include "geometry/surface_quadrature.hpp"
#include "stokes/duffy_rule.hpp"
#include "stokes/kernels.hpp"
#include "stokes/options.hpp"
#include "stokes/symmetry.hpp"

namespace vekta::stokes {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The parametric rules and their interpolation weights: fixed for a (mesh, options) pair.
/// The Duffy rule about centre node c has its points on lines of fixed eta or xi (RuleLine),
/// so a field is interpolated line by line: G_i = Σ_j h_j(eta_line) F_ij once per line
/// ([K, N_B] per line), then f(p) = Σ_i h_i(xi_p) G_i per point (and likewise for xi lines).
/// Tables are O(R N_B) (R = Duffy points of all centres), not the dense O(R N_B^2).
class QuadratureTables {
 public:
  QuadratureTables(const geometry::SurfaceMesh& mesh, const BieOptions& options);

  const geometry::SurfaceMesh& mesh() const { return *mesh_; }
  const BieOptions& options() const { return options_; }
  const geometry::SurfaceQuadrature& regular() const { return regular_; }
  int regular_per_element() const {
    return regular_.points_per_direction() * regular_.points_per_direction();
  }

  /// Rows [duffy_offset(c), duffy_offset(c+1)) of the Duffy tables belong to the rule about
  /// node c = i + N_B j of an element.
  Eigen::Index duffy_offset(int c) const { return offset_[static_cast<size_t>(c)]; }
  Eigen::Index duffy_size(int c) const { return duffy_offset(c + 1) - duffy_offset(c); }
  Eigen::Index duffy_rows() const { return offset_.back(); }
  Eigen::Index max_duffy_size() const { return max_rule_; }
  const Eigen::VectorXd& duffy_weights() const { return weight_; }  // [R]
  /// h_i at the 1-D points of the regular rule, [M, N_B] row-major.
  const RowMatrix& regular_interpolation() const { return regular_h_; }

  /// Values of K nodal fields of one element at the points of the rule about centre c.
  /// fe: column-major [K, N_B^2] (the element's columns of a [K, N] field), fe_t: the same
  /// columns of transpose_nodes(field) (used by the lines of fixed xi);
  /// out: component k of rule point p at out[k * stride + p].
  void interpolate(int c, const double* fe, const double* fe_t, int k, double* out,
                   Eigen::Index stride) const;
  /// x, x_xi, x_eta of one element at the points of the rule about centre c:
  /// xe, xe_t column-major [3, N_B^2] (as fe, fe_t); component k of x at x[k * x_stride + p],
  /// of x_xi at tangents[k * t_stride + p] and of x_eta at tangents[(3 + k) * t_stride + p].
  void interpolate_geometry(int c, const double* xe, const double* xe_t, double* x,
                            Eigen::Index x_stride, double* tangents, Eigen::Index t_stride) const;
  /// The adjoint of interpolate() for a symmetric 3x3 kernel: given s_p (6 components, xx xy xz
  /// yy yz zz, component k at s[k * stride + p]) at the points of the rule about c, adds
  /// Σ_p s_p h_i(xi_p) h_j(eta_p) to out[k N_B^2 + i + N_B j] (the element's nodes).
  void contract(int c, const double* s, Eigen::Index stride, double* out) const;

 private:
  const geometry::SurfaceMesh* mesh_;
  BieOptions options_;
  geometry::SurfaceQuadrature regular_;
  std::vector<Eigen::Index> offset_;  // [N_B^2 + 1]: first row of the rule about centre c
  std::vector<size_t> line_offset_;   // [N_B^2 + 1]: first line of the rule about centre c
  std::vector<RuleLine> lines_;       // rows are global table rows
  RowMatrix line_h_, line_dh_;        // [L, N_B]: h_m, h_m' at the fixed coordinate of each line
  // h_m and h_m' at the varying coordinate of each point, line by line, so that a line's values
  // are contiguous: for line [b, b + n), h_m(p) at line_point_h_[N_B b + m n + p - b], h_m'(p)
  // likewise in line_point_dh_ ([N_B R] each).
  Eigen::VectorXd line_point_h_, line_point_dh_;
  RowMatrix point_h_t_;     // [R, N_B]: the same h_m, point by point (contract)
  RowMatrix regular_h_;     // [M, N_B]: h_i at the regular rule's 1-D points
  Eigen::VectorXd weight_;  // [R]
  Eigen::Index max_rule_ = 0;
};

/// The node-transposed copy of a field [K, N]: element column i + N_B j moved to j + N_B i.
Eigen::MatrixXd transpose_nodes(const Eigen::MatrixXd& field, int n_b);
void transpose_nodes(const Eigen::Ref<const Eigen::MatrixXd>& field, int n_b,
                     Eigen::Ref<Eigen::MatrixXd> out);

/// One Duffy-integrated (element, centre node) pair of a target.
struct NearPair {
  int element;
  int centre;  // node index i + N_B j within the element
  bool operator==(const NearPair&) const = default;
};

/// Which (target, element) pairs of a geometry are integrated by a Duffy rule, and about which
/// centre node: the near field. It is a piecewise-constant function of the geometry, so a
/// velocity evaluated with the near field of its own geometry jumps (by the difference between
/// the regular and the Duffy rule) where a target crosses the near distance. A time step that
/// evaluates all its stages with the near field of its start geometry sees a smooth velocity,
/// and its embedded error estimate keeps its order (dynamics/simulation.cpp).
struct NearField {
  std::vector<int>
      pair_begin;  // [T + 1]: the pairs of target t are pairs[pair_begin[t], pair_begin[t+1])
  std::vector<NearPair> pairs;  // sorted by element within a target
  bool operator==(const NearField&) const = default;
};

/// The layer potentials of one surface geometry x (node positions, shape [3, N]) at a set of
/// targets: every node, or the representatives of a Symmetry (then the densities are invariant
/// fields and the potentials at the other nodes follow by symmetry). The object is a workspace:
/// reset() re-targets it to a new geometry and reuses every buffer, so that repeated solves do
/// not allocate. Not for concurrent use (its evaluations parallelise internally).
class LayerPotentials {
 public:
  /// Targets: every node (symmetry null) or symmetry->representatives(); `symmetry` must outlive
  /// it.
  explicit LayerPotentials(const QuadratureTables& tables, const Symmetry* symmetry = nullptr);
  /// All nodes as targets, reset to x at once.
  LayerPotentials(const QuadratureTables& tables, const Eigen::Matrix3Xd& x,
                  bool store_duffy_geometry = true, const NearField* near = nullptr);

  /// Geometry x [3, N] (kept by reference until the next reset). store_duffy_geometry: keep x
  /// and n dS at the Duffy points of every instance in use for repeated double-layer
  /// applications and for assembly; otherwise each single layer recomputes them per (element,
  /// centre) in a cache-resident buffer. near: the near field to use (of a nearby geometry,
  /// same targets), or null to classify x's own.
  void reset(const Eigen::Matrix3Xd& x, bool store_duffy_geometry, const NearField* near = nullptr);

  int n_targets() const { return static_cast<int>(targets_.size()); }
  /// Node index of each target.
  const std::vector<int>& targets() const { return targets_; }

  /// ∮ S(x, x0) · f(x) dS(x) at every target x0; f shape [3, N] -> out [3, T].
  void single_layer(const Eigen::Matrix3Xd& f, Eigen::Ref<Eigen::Matrix3Xd> out) const;
  Eigen::Matrix3Xd single_layer(const Eigen::Matrix3Xd& f) const;
  /// PV∮ u(x) · T(x, x0) · n(x) dS(x) at every target, by u(x) - u(x0) subtraction and
  /// PV∮ T·n dS = -4π I; u shape [3, N] -> out [3, T].
  void double_layer(const Eigen::Matrix3Xd& u, Eigen::Ref<Eigen::Matrix3Xd> out) const;
  Eigen::Matrix3Xd double_layer(const Eigen::Matrix3Xd& u) const;
  /// The single (double) layer of two densities at once, out_f = S[f], out_g = S[g]: the
  /// geometry at each quadrature point is read once and the kernel's r-dependent part is
  /// shared. Each result is the one-density call's, bit for bit where AVX-512 is used (the same
  /// products in the same order; to round-off otherwise). Out arguments must not alias inputs.
  void single_layer_pair(const Eigen::Matrix3Xd& f, const Eigen::Matrix3Xd& g,
                         Eigen::Ref<Eigen::Matrix3Xd> out_f,
                         Eigen::Ref<Eigen::Matrix3Xd> out_g) const;
  void double_layer_pair(const Eigen::Matrix3Xd& u, const Eigen::Matrix3Xd& v,
                         Eigen::Ref<Eigen::Matrix3Xd> out_u,
                         Eigen::Ref<Eigen::Matrix3Xd> out_v) const;
  /// The double layer as a dense matrix on the reduced unknowns: D [3T, 3T] with
  /// D vec(v) = vec(double_layer(expand(v))) for v [3, T] (expand by the symmetry's factors;
  /// without symmetry v is the nodal field). The same quadrature as double_layer().
  void assemble_double_layer(Eigen::Ref<Eigen::MatrixXd> D) const;
  /// Its transpose D^T (the layout assembly writes contiguously).
  void assemble_double_layer_transposed(Eigen::Ref<Eigen::MatrixXd> Dt) const;
  /// w [3, T] with normal_flux(expand(v)) = Σ_r w_r · v_r.
  void flux_weights(Eigen::Ref<Eigen::Matrix3Xd> w) const;

  /// The Duffy pairs of target t (diagnostics and tests).
  std::vector<NearPair> near_pairs(int t) const;
  /// The near field in use.
  const NearField& near_field() const { return near_; }
  /// Surface area by the regular rule.
  double area() const { return wq_.sum(); }
  /// The flux ∮ u·n dS of a nodal field u [3, N], by the regular rule.
  double normal_flux(const Eigen::Matrix3Xd& u) const;
  /// normal_flux of density d (0, or 1 of a pair) of the last double layer, from the values at
  /// the regular points that the double layer interpolated anyway (equal to normal_flux of it).
  double density_flux(int d) const { return density_flux_[static_cast<size_t>(d)]; }
  /// n dS at the regular points, [3, N_E M^2] (row k: component k).
  const RowMatrix& normal_weights() const { return mq_; }

 private:
  void classify_targets();
  void index_instances();
  /// x (rows 0-2), n dS (rows 3-5) and dS (row 6) at the points of the rule about centre c of
  /// element e, into out [7, stride]; scratch: [6, scratch_stride] for the tangents.
  void duffy_geometry(int c, int e, double* out, Eigen::Index stride, double* scratch,
                      Eigen::Index scratch_stride) const;
  /// The single (double) layers of D = 1 or 2 densities: the evaluations above.
  template <int D>
  void single_layers(const Eigen::Matrix3Xd* const (&f)[D],
                     Eigen::Ref<Eigen::Matrix3Xd>* const (&out)[D]) const;
  template <int D>
  void double_layers(const Eigen::Matrix3Xd* const (&u)[D],
                     Eigen::Ref<Eigen::Matrix3Xd>* const (&out)[D]) const;
  /// The nodal field the D densities are interpolated from ([3D, N], density d in rows 3d..3d+2;
  /// for D = 1 the density itself), and its node-transposed copy in `transposed`.
  template <int D>
  const double* stack(const Eigen::Matrix3Xd* const (&f)[D], const double*& transposed) const;
  /// ∮ u·n dS by the regular rule, from u's values q [3, N_E M^2] at the regular points.
  double regular_flux(const RowMatrix& q) const { return (q.array() * mq_.array()).sum(); }
  /// Per-thread scratch of at least `rows` rows of max_duffy_size() columns.
  RowMatrix& thread_buffer(int rows) const;

  const QuadratureTables* tables_;
  const Symmetry* symmetry_;
  std::vector<int> targets_;
  const Eigen::Matrix3Xd* x_ = nullptr;
  Eigen::MatrixXd x_t_;  // transpose_nodes(x), [3, N]
  int n_elements_, per_element_;
  RowMatrix xq_, mq_;        // regular points: position and n dS, [3, N_E M^2]
  Eigen::VectorXd wq_;       // regular dS, [N_E M^2]
  Eigen::MatrixXd t1_, t2_;  // regular-point tangents (scratch of reset), [3, N_E M^2]
  // Stored Duffy geometry of the instances in use: x (rows 0-2), n dS (3-5), dS (6); instance
  // task = c N_E + e starts at column inst_store_[task] (-1: not in use). Grow-only capacity.
  RowMatrix xd_;
  bool stored_ = false;
  std::vector<Eigen::Index> inst_store_;
  NearField near_;  // the Duffy pairs of every target
  // Instances (centre c, element e), index c N_E + e: the pairs that use each, [N_E N_B^2 + 1]
  std::vector<int> inst_begin_, inst_pairs_, pair_target_, inst_fill_;
  std::vector<int> used_instances_;  // tasks with at least one pair, ascending
  // Scratch of the evaluations (grow-only).
  mutable std::array<Eigen::Matrix3Xd, 2> near_sum_;  // Duffy part of each pair, per density
  mutable std::array<RowMatrix, 2> field_q_;          // the densities at the regular points
  mutable Eigen::MatrixXd field_t_;                   // transpose_nodes of a density
  mutable Eigen::MatrixXd stacked_, stacked_t_;       // two densities stacked [6, N], transposed
  mutable std::array<double, 2> density_flux_{};      // of the last double layer's densities
  mutable std::vector<RowMatrix> thread_buf_;
  std::vector<std::vector<NearPair>> classify_buf_;  // per target, reused by classify_targets
};

}  // namespace vekta::stokes
