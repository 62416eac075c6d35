#include "render/results_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/errors.hpp"
#include "io/h5file.hpp"

namespace vekta::render {

namespace {

std::unique_ptr<io::H5File> open(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(path, "file", "", "no such results file");
  try {
    return std::make_unique<io::H5File>(path, io::H5File::Mode::read_only);
  } catch (const std::runtime_error&) {
    throw InputError(path, "file", "", "not an HDF5 results file of vekta simulate");
  }
}

std::string shortest(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::vector<double> RunFile::read(const std::string& dataset,
                                  std::vector<unsigned long long>* shape) const {
  const auto h5 = open(path_);
  if (!h5->exists(dataset))
    throw InputError(path_, dataset, "", "the results file has no such dataset");
  std::vector<hsize_t> s;
  std::vector<double> v = h5->read_doubles(dataset, &s);
  if (shape) shape->assign(s.begin(), s.end());
  return v;
}

RunFile::RunFile(const std::string& path) : path_(path) {
  n_elements_ = static_cast<int>(read("/mesh/n_elements", nullptr).at(0));
  n_b_ = static_cast<int>(read("/mesh/n_b", nullptr).at(0));
  um_per_unit_ = read("/mesh/length_to_R0", nullptr).at(0) * read("/units/R0_um", nullptr).at(0);
  t_ = read("/frames/t", nullptr);
  std::vector<unsigned long long> shape;
  x_ = read("/frames/x", &shape);
  const std::vector<unsigned long long> want{
      t_.size(), static_cast<unsigned long long>(n_elements_),
      static_cast<unsigned long long>(n_b_), static_cast<unsigned long long>(n_b_), 3};
  if (shape != want || t_.empty())
    throw InputError(path_, "/frames/x", "", "shape does not match /frames/t and /mesh");
  const auto h5 = open(path_);
  if (h5->exists("/scene/resolved")) {
    const auto j = nlohmann::json::parse(h5->read_string("/scene/resolved"), nullptr, false);
    if (j.contains("flow") && j["flow"].contains("capillary_number"))
      capillary_number_ = j["flow"]["capillary_number"].get<double>();
  }
}

Eigen::Matrix3Xd RunFile::positions(int f) const {
  const Eigen::Index n = static_cast<Eigen::Index>(n_elements_) * n_b_ * n_b_;
  // [e, j, i, xyz] per frame is exactly column e N_B^2 + i + N_B j of a column-major [3, N].
  return Eigen::Map<const Eigen::Matrix3Xd>(x_.data() + 3 * n * f, 3, n);
}

double RunFile::prestress_at(double t) const {
  const std::vector<double> ts = read("/timeseries/t", nullptr);
  const std::vector<double> alpha = read("/timeseries/alpha", nullptr);
  if (ts.empty() || ts.size() != alpha.size())
    throw InputError(path_, "/timeseries/alpha", "", "length differs from /timeseries/t");
  // Linear interpolation in t, held constant beyond the ends.
  const auto hi = std::lower_bound(ts.begin(), ts.end(), t);
  if (hi == ts.begin()) return alpha.front();
  if (hi == ts.end()) return alpha.back();
  const size_t k = static_cast<size_t>(hi - ts.begin());
  const double w = (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
  return (1.0 - w) * alpha[k - 1] + w * alpha[k];
}

Eigen::VectorXd RunFile::field(int f, ColorField which) const {
  const Eigen::Index n = static_cast<Eigen::Index>(n_elements_) * n_b_ * n_b_;
  if (which == ColorField::none) return {};
  if (which == ColorField::prestress)
    return Eigen::VectorXd::Constant(n, prestress_at(t_[static_cast<size_t>(f)]));
  const std::string name = "/frames/" + to_string(which);
  std::vector<unsigned long long> shape;
  const std::vector<double> v = read(name, &shape);
  if (shape.size() != 4 || shape[0] != t_.size() ||
      shape[1] * shape[2] * shape[3] != static_cast<unsigned long long>(n))
    throw InputError(path_, name, "", "shape is not (F, N_E, N_B, N_B)");
  return Eigen::Map<const Eigen::VectorXd>(v.data() + n * f, n);
}

std::pair<double, double> RunFile::field_range(const std::vector<int>& frames,
                                               ColorField which) const {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int f : frames) {
    const Eigen::VectorXd v = field(f, which);
    if (v.size() == 0) continue;
    lo = std::min(lo, v.minCoeff());
    hi = std::max(hi, v.maxCoeff());
  }
  return {lo, hi};
}

int RunFile::frame_at_time(double t) const {
  // Half a frame spacing of slack at each end (one frame: 1e-9 of the time scale).
  const double slack = t_.size() > 1 ? 0.5 * (t_.back() - t_.front()) / (t_.size() - 1) : 1e-9;
  if (!(t >= t_.front() - slack && t <= t_.back() + slack))
    throw InputError(path_, "--time", shortest(t),
                     "outside the run's frames, t in [" + shortest(t_.front()) + ", " +
                         shortest(t_.back()) + "]");
  size_t best = 0;
  for (size_t k = 1; k < t_.size(); ++k)
    if (std::abs(t_[k] - t) < std::abs(t_[best] - t)) best = k;
  return static_cast<int>(best);
}

}  // namespace vekta::render
