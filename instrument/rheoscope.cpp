#include "instrument/rheoscope.hpp"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <random>
#include <stdexcept>

namespace vekta::instrument {

double silhouette_deformation(const optics::Mask& m) {
  double w = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (int iy = 0; iy < m.n; ++iy)
    for (int ix = 0; ix < m.n; ++ix) {
      const double c = m.coverage[static_cast<size_t>(iy * m.n + ix)];
      if (c == 0.0) continue;
      const double x = ix + 0.5, y = iy + 0.5;  // pixel units: D is scale-free
      w += c;
      sx += c * x;
      sy += c * y;
      sxx += c * x * x;
      sxy += c * x * y;
      syy += c * y * y;
    }
  if (w <= 0.0) throw std::invalid_argument("silhouette_deformation: empty mask");
  const double mx = sx / w, my = sy / w;
  const double cxx = sxx / w - mx * mx, cxy = sxy / w - mx * my, cyy = syy / w - my * my;
  const double mean = 0.5 * (cxx + cyy), dev = std::hypot(0.5 * (cxx - cyy), cxy);
  const double a = std::sqrt(mean + dev), b = std::sqrt(std::max(mean - dev, 0.0));
  return (a - b) / (a + b);
}

std::vector<double> lognormal_nodes(double mean, double cv, int K) {
  if (!(mean > 0.0) || !(cv >= 0.0) || K < 1)
    throw std::invalid_argument("lognormal_nodes: needs mean > 0, cv >= 0, K >= 1");
  if (cv == 0.0 || K == 1) return std::vector<double>(static_cast<size_t>(K), mean);
  const double s2 = std::log1p(cv * cv), s = std::sqrt(s2), mu = std::log(mean) - 0.5 * s2;
  const boost::math::normal standard;
  std::vector<double> nodes;
  for (int k = 0; k < K; ++k)
    nodes.push_back(std::exp(mu + s * boost::math::quantile(standard, (k + 0.5) / K)));
  return nodes;
}

namespace {

/// Uniform in [0, 1) from the top 53 bits of a 64-bit Mersenne twister (portable bits).
double uniform(std::mt19937_64& g) {
  return static_cast<double>(g() >> 11) * 0x1.0p-53;
}

size_t pick(std::mt19937_64& g, size_t n) {
  return std::min(n - 1, static_cast<size_t>(uniform(g) * static_cast<double>(n)));
}

/// Sample quantile with linear interpolation between order statistics (Hyndman-Fan type 7).
double quantile(std::vector<double> sorted, double p) {
  const double h = p * static_cast<double>(sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(h)), hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

RheoscopeDistribution sample_rheoscope(const std::vector<RheoscopeStratum>& strata, int cells,
                                       double swollen_fraction, std::uint64_t seed) {
  if (cells < 2) throw std::invalid_argument("sample_rheoscope: needs at least two cells");
  std::vector<const RheoscopeStratum*> by_geometry[2];
  for (const RheoscopeStratum& s : strata) {
    if (s.frame_D_xy.empty())
      throw std::invalid_argument("sample_rheoscope: a stratum has no frames");
    by_geometry[s.swollen ? 1 : 0].push_back(&s);
  }
  if ((swollen_fraction < 1.0 && by_geometry[0].empty()) ||
      (swollen_fraction > 0.0 && by_geometry[1].empty()))
    throw std::invalid_argument("sample_rheoscope: no stratum for a geometry that can be drawn");
  std::mt19937_64 g(seed);
  RheoscopeDistribution d;
  d.cells = cells;
  for (int c = 0; c < cells; ++c) {
    const auto& pool = by_geometry[uniform(g) < swollen_fraction ? 1 : 0];
    const RheoscopeStratum& s = *pool[pick(g, pool.size())];
    d.samples.push_back(s.frame_D_xy[pick(g, s.frame_D_xy.size())]);
  }
  double sum = 0;
  for (double v : d.samples) sum += v;
  d.mean = sum / cells;
  double ss = 0;
  for (double v : d.samples) ss += (v - d.mean) * (v - d.mean);
  d.sd = std::sqrt(ss / (cells - 1));
  std::vector<double> sorted = d.samples;
  std::sort(sorted.begin(), sorted.end());
  d.min = sorted.front();
  d.max = sorted.back();
  d.p025 = quantile(sorted, 0.025);
  d.p975 = quantile(sorted, 0.975);
  constexpr double kBin = 0.01;
  const double first = kBin * std::floor(d.min / kBin);
  const int bins = std::max(1, static_cast<int>(std::ceil((d.max - first) / kBin + 1e-9)));
  for (int b = 0; b <= bins; ++b) d.bin_edges.push_back(first + kBin * b);
  d.counts.assign(static_cast<size_t>(bins), 0);
  for (double v : d.samples)
    ++d.counts[static_cast<size_t>(std::clamp(static_cast<int>((v - first) / kBin), 0, bins - 1))];
  return d;
}

}  // namespace vekta::instrument
