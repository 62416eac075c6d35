// The step record's field table (/timeseries/*): every field written, read and summarised once.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "dynamics/step_record.hpp"

namespace vekta::dynamics {
namespace {

TEST(StepRecordFields, NamesAreDistinctAndEveryValueGoesToItsOwnField) {
  std::set<std::string> names;
  for (const StepField& f : kStepFields) names.insert(f.name);
  EXPECT_EQ(names.size(), std::size(kStepFields));
  EXPECT_EQ(step_record_names().size(), std::size(kStepFields));

  std::vector<double> v;
  for (size_t k = 0; k < std::size(kStepFields); ++k) v.push_back(1.0 + static_cast<double>(k));
  const StepRecord r = record_from_values(v);
  EXPECT_EQ(values(r), v);
  // Every value lands in a distinct place of the record: the record holds all of them.
  std::set<double> seen{r.t,
                        r.dt,
                        r.L,
                        r.W,
                        r.S,
                        r.D,
                        r.D_xy,
                        r.phi_deg,
                        r.area,
                        r.volume,
                        r.area_error,
                        r.volume_error,
                        r.tau_min,
                        r.tau_max,
                        r.edge_curvature,
                        r.alpha,
                        r.gmres_iterations,
                        r.marker_angle,
                        r.evaluations,
                        r.asymmetry};
  for (int i = 0; i < 3; ++i) {
    seen.insert(r.tau_min_at[i]);
    seen.insert(r.tau_max_at[i]);
    seen.insert(r.centroid[i]);
  }
  EXPECT_EQ(seen.size(), std::size(kStepFields));
  EXPECT_EQ(r.t, 1.0);                                                  // the file's first column
  EXPECT_EQ(r.asymmetry, static_cast<double>(std::size(kStepFields)));  // and its last
}

TEST(StepRecordFields, WrongNumberOfValuesThrows) {
  EXPECT_THROW(record_from_values(std::vector<double>(3, 0.0)), std::invalid_argument);
}

TEST(StepRecordFields, SummaryHasTheSummaryFieldsOnly) {
  StepRecord r;
  r.D_xy = 0.25;
  r.dt = 1e-3;
  const nlohmann::json j = summary_json(r);
  size_t expected = 0;
  for (const StepField& f : kStepFields) {
    expected += f.in_summary;
    EXPECT_EQ(j.contains(f.name), f.in_summary) << f.name;
  }
  EXPECT_EQ(j.size(), expected);
  EXPECT_EQ(j.at("D_xy").get<double>(), 0.25);
  for (const char* key : {"t", "L", "W", "S", "D", "D_xy", "phi_deg", "area", "volume",
                          "area_error", "volume_error", "tau_min", "tau_max", "alpha"})
    EXPECT_TRUE(j.contains(key)) << key;
}

}  // namespace
}  // namespace vekta::dynamics
