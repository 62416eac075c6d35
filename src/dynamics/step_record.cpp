#include "dynamics/step_record.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>

namespace vekta::dynamics {

const std::vector<std::string>& step_record_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const StepField& f : kStepFields) n.emplace_back(f.name);
    return n;
  }();
  return names;
}

std::vector<double> values(const StepRecord& r) {
  StepRecord copy = r;  // the accessors give references
  std::vector<double> v;
  v.reserve(std::size(kStepFields));
  for (const StepField& f : kStepFields) v.push_back(f.at(copy));
  return v;
}

StepRecord record_from_values(const std::vector<double>& v) {
  if (v.size() != std::size(kStepFields))
    throw std::invalid_argument("record_from_values: " + std::to_string(v.size()) + " values for " +
                                std::to_string(std::size(kStepFields)) + " fields");
  StepRecord r;
  for (size_t k = 0; k < v.size(); ++k) kStepFields[k].at(r) = v[k];
  return r;
}

nlohmann::json summary_json(const StepRecord& r) {
  StepRecord copy = r;
  nlohmann::json j = nlohmann::json::object();
  for (const StepField& f : kStepFields)
    if (f.in_summary) j[f.name] = f.at(copy);
  return j;
}

std::optional<StepCollapse> step_collapse(const std::vector<StepRecord>& records) {
  const size_t n = records.size(), w = static_cast<size_t>(kCollapseWindow);
  if (n < 4 * w) return std::nullopt;
  double recent = 0.0;
  for (size_t k = n - w; k < n; ++k) recent += records[k].dt;
  recent /= static_cast<double>(w);
  // The median of at most kCollapseSamples evenly spaced steps: the check runs inside the time
  // loop, and a long run has 1e5 records.
  const size_t stride = (n + kCollapseSamples - 1) / kCollapseSamples;
  std::vector<double> dt;
  dt.reserve(n / stride + 1);
  for (size_t k = 0; k < n; k += stride) dt.push_back(records[k].dt);
  std::nth_element(dt.begin(), dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2), dt.end());
  const double median = dt[dt.size() / 2];
  if (recent < kCollapseRatio * median) return StepCollapse{recent, median};
  return std::nullopt;
}

}  // namespace vekta::dynamics
