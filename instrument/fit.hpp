#pragma once
// Fitting G_s to a measured EI(σ) curve against a model curve D_xy(Ca) from a sweep
// (docs/method.md §9). Independent of how the model curve was produced.
#include <boost/math/interpolators/cubic_hermite.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/names.hpp"
#include "instrument/curve_csv.hpp"

namespace vekta::instrument {

/// How the model curve's node slopes are chosen (docs/method.md §9).
enum class ModelInterpolant {
  /// The not-a-knot cubic spline's slopes, clipped by Hyman's filter where monotonicity needs
  /// it: fourth order in the spacing of smooth monotone data (the default).
  spline,
  /// Fritsch-Butland slopes (Boost's pchip, one-sided secants at the ends): second order. The
  /// interpolant of every fit before 2026-12-24, kept to compare against.
  pchip,
};
/// Their names on the command line and in the fit's JSON (`vekta fit --interpolant`).
inline constexpr auto kModelInterpolantNames = names::table<ModelInterpolant>(
    {{ModelInterpolant::spline, "spline"}, {ModelInterpolant::pchip, "pchip"}});

/// D_xy(Ca) through the points (Ca_k, D_k) of a sweep: a piecewise cubic Hermite interpolant in
/// log Ca, evaluated by Boost.Math's cubic_hermite, monotone wherever the data are (Fritsch &
/// Carlson 1980). A quick sweep may have 2 points (the line) or 3 (the parabola, filtered).
class ModelCurve {
 public:
  /// Ca strictly ascending and > 0, at least 2 points; `source` names the model in messages.
  /// Throws std::invalid_argument on a bad table.
  ModelCurve(std::vector<double> capillary_number, std::vector<double> D_xy,
             std::string source = "model", ModelInterpolant interpolant = ModelInterpolant::spline);
  /// D_xy at Ca in [Ca_min, Ca_max]; throws std::domain_error outside.
  double operator()(double capillary_number) const;
  double Ca_min() const { return ca_.front(); }
  double Ca_max() const { return ca_.back(); }
  /// True when the tabulated D_xy is strictly increasing (then so is the interpolant).
  bool increasing() const { return increasing_; }
  /// Ca with D(Ca) = D_xy, for an increasing curve; nullopt outside [D(Ca_min), D(Ca_max)].
  /// Throws std::logic_error if the curve is not increasing.
  std::optional<double> inverse(double D_xy) const;
  const std::string& source() const { return source_; }
  ModelInterpolant interpolant() const { return interpolant_; }
  const std::vector<double>& capillary_numbers() const { return ca_; }
  const std::vector<double>& D_xy_values() const { return d_; }

 private:
  std::vector<double> ca_, d_;
  std::string source_;
  ModelInterpolant interpolant_;
  bool increasing_ = false;
  boost::math::interpolators::cubic_hermite<std::vector<double>> spline_;  // D(log Ca)
};

struct PointResidual {
  int line = 0;  // CSV line
  double shear_stress_Pa = 0.0;
  double capillary_number = 0.0;  // l σ / Ĝ_s
  double EI = 0.0;                // measured
  double D_model = 0.0;           // D(Ca) at the fitted G_s
  double residual = 0.0;          // EI - D_model
  double normalised = 0.0;        // residual / sd (weighted) or residual / σ̂ (unweighted)
};

struct FitResult {
  double G_s_uN_per_m = 0.0;
  double ci_low_uN_per_m = 0.0, ci_high_uN_per_m = 0.0;  // profile-likelihood interval
  /// True when the interval reached an end of the admissible G_s range (the true bound lies
  /// beyond it: the model curve does not cover enough Ca).
  bool ci_low_at_range_end = false, ci_high_at_range_end = false;
  double confidence = 0.95;
  /// G_s for which every measured stress maps inside [Ca_min, Ca_max].
  double range_low_uN_per_m = 0.0, range_high_uN_per_m = 0.0;
  bool weighted = false;       // the CSV's SDs were used (weights 1/sd²)
  double objective = 0.0;      // χ² = Σ r²/sd² (weighted) or S = Σ r² (unweighted)
  int degrees_of_freedom = 0;  // n - 1
  double sigma_hat = 0.0;      // sqrt(Σ r²/(n-1)): the residual SD (both cases)
  /// χ²/(n-1) of a weighted fit (NaN unweighted). Far above 1, the model does not describe the
  /// data within their SDs, and the Δχ² interval is then too narrow to mean much.
  double reduced_chi2 = 0.0;
  std::vector<PointResidual> residuals;  // in CSV order
};

/// Least squares in log G_s (weights 1/sd² when the curve has SDs, else unweighted with σ̂²
/// from the residuals), model EI_i = D(l σ_i / G_s). Interval by profile likelihood:
/// weighted, χ²(G_s) - χ²_min <= χ²_1(confidence) (3.84 at 95 %); unweighted,
/// S(G_s) <= S_min (1 + F_{1,n-1}(confidence)/(n-1)) (the F form of the likelihood ratio).
/// Throws InputError naming the CSV line of the first point outside the model's Ca range when
/// no G_s maps every stress inside it, and when an unweighted curve has fewer than 2 points.
FitResult fit_shear_modulus(const MeasuredCurve& curve, const ModelCurve& model, double length_um,
                            double confidence = 0.95);

/// The model at the fitted G_s: EI = D(l σ/G_s) at the given stresses (nullopt outside).
std::vector<std::optional<double>> fitted_curve(const FitResult& fit, const ModelCurve& model,
                                                double length_um,
                                                const std::vector<double>& shear_stress_Pa);

struct PointInversion {
  int line = 0;
  double shear_stress_Pa = 0.0;
  double EI = 0.0;
  bool inside = false;            // EI within the model's D range; if false, the rest is NaN
  double capillary_number = 0.0;  // Ca with D(Ca) = EI
  double G_s_uN_per_m = 0.0;      // l σ / Ca
  /// Interval from EI ± z sd (z = 1.96 at 95 %), NaN without SDs; an end beyond the model's D
  /// range is clipped to the G_s of Ca_max or Ca_min and flagged.
  double low_uN_per_m = 0.0, high_uN_per_m = 0.0;
  bool low_clipped = false, high_clipped = false;
};

/// `--per-point`: inverts each point alone, G_s,i = l σ_i / Ca_i with D(Ca_i) = EI_i (needs an
/// increasing model; throws InputError naming the model otherwise).
std::vector<PointInversion> invert_per_point(const MeasuredCurve& curve, const ModelCurve& model,
                                             double length_um, double confidence = 0.95);

}  // namespace vekta::instrument
