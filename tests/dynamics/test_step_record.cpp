// The step record's field table (/timeseries/*): every field written, read and summarised once;
// and the checkpoint reader.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <tuple>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "dynamics/run_file.hpp"
#include "dynamics/simulation.hpp"
#include "dynamics/step_record.hpp"
#include "io/h5file.hpp"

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

// The /timeseries names in file order as 49dead2 wrote them, each with the record member that
// goes there: a swapped name or member in kStepFields reads old files wrongly, and only a list
// written independently of the table can show it.
TEST(StepRecordFields, NamesAndMembersAreTheFilesOfBefore) {
  const std::vector<std::pair<std::string, double& (*)(StepRecord&)>> expected = {
      {"t", [](StepRecord& r) -> double& { return r.t; }},
      {"dt", [](StepRecord& r) -> double& { return r.dt; }},
      {"L", [](StepRecord& r) -> double& { return r.L; }},
      {"W", [](StepRecord& r) -> double& { return r.W; }},
      {"S", [](StepRecord& r) -> double& { return r.S; }},
      {"D", [](StepRecord& r) -> double& { return r.D; }},
      {"D_xy", [](StepRecord& r) -> double& { return r.D_xy; }},
      {"phi_deg", [](StepRecord& r) -> double& { return r.phi_deg; }},
      {"area", [](StepRecord& r) -> double& { return r.area; }},
      {"volume", [](StepRecord& r) -> double& { return r.volume; }},
      {"area_error", [](StepRecord& r) -> double& { return r.area_error; }},
      {"volume_error", [](StepRecord& r) -> double& { return r.volume_error; }},
      {"tau_min", [](StepRecord& r) -> double& { return r.tau_min; }},
      {"tau_max", [](StepRecord& r) -> double& { return r.tau_max; }},
      {"tau_min_x", [](StepRecord& r) -> double& { return r.tau_min_at.x(); }},
      {"tau_min_y", [](StepRecord& r) -> double& { return r.tau_min_at.y(); }},
      {"tau_min_z", [](StepRecord& r) -> double& { return r.tau_min_at.z(); }},
      {"tau_max_x", [](StepRecord& r) -> double& { return r.tau_max_at.x(); }},
      {"tau_max_y", [](StepRecord& r) -> double& { return r.tau_max_at.y(); }},
      {"tau_max_z", [](StepRecord& r) -> double& { return r.tau_max_at.z(); }},
      {"edge_curvature", [](StepRecord& r) -> double& { return r.edge_curvature; }},
      {"alpha", [](StepRecord& r) -> double& { return r.alpha; }},
      {"gmres_iterations", [](StepRecord& r) -> double& { return r.gmres_iterations; }},
      {"centroid_x", [](StepRecord& r) -> double& { return r.centroid.x(); }},
      {"centroid_y", [](StepRecord& r) -> double& { return r.centroid.y(); }},
      {"centroid_z", [](StepRecord& r) -> double& { return r.centroid.z(); }},
      {"marker_angle", [](StepRecord& r) -> double& { return r.marker_angle; }},
      {"evaluations", [](StepRecord& r) -> double& { return r.evaluations; }},
      {"asymmetry", [](StepRecord& r) -> double& { return r.asymmetry; }},
  };
  ASSERT_EQ(step_record_names().size(), expected.size());
  for (size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(step_record_names()[k], expected[k].first) << k;
    StepRecord r;
    expected[k].second(r) = 7.0;  // set through the independent list only
    EXPECT_EQ(values(r)[k], 7.0) << expected[k].first;
  }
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

namespace vekta::dynamics {
namespace {

/// A checkpoint with the given numbers of position, velocity and scalar values.
std::string checkpoint_file(size_t nx, size_t nu, size_t nc) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("vekta_checkpoint_" + std::to_string(::getpid()) + ".h5"))
                               .string();
  io::H5File h5(path, io::H5File::Mode::create);
  const std::vector<double> x(nx, 0.5), u(nu, 0.25), c(nc, 1.0);
  h5.write_doubles("/checkpoint/x", x.data(), {nx});
  h5.write_doubles("/checkpoint/u", u.data(), {nu});
  h5.write_doubles("/checkpoint/scalars", c.data(), {nc});
  return path;
}

TEST(Checkpoint, NodeCountComesFromThePositions) {
  const std::string path = checkpoint_file(9, 9, 12);
  const io::H5File h5(path, io::H5File::Mode::read_only);
  const RunState s = read_checkpoint(h5);
  EXPECT_EQ(s.x.cols(), 3);
  EXPECT_EQ(s.u(2, 2), 0.25);
  EXPECT_EQ(s.prestress.alpha, 1.0);
  std::filesystem::remove(path);
}

TEST(Checkpoint, WrongSizesAreInputErrorsNamingTheDataset) {
  for (const auto& [nx, nu, nc, key] : std::vector<std::tuple<size_t, size_t, size_t, std::string>>{
           {7, 9, 12, "/checkpoint/x"},
           {9, 6, 12, "/checkpoint/u"},
           {9, 9, 11, "/checkpoint/scalars"}}) {
    const std::string path = checkpoint_file(nx, nu, nc);
    const io::H5File h5(path, io::H5File::Mode::read_only);
    try {
      read_checkpoint(h5);
      ADD_FAILURE() << key << " of the wrong size was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key);
      EXPECT_EQ(e.file(), path);
    }
    std::filesystem::remove(path);
  }
}

}  // namespace
}  // namespace vekta::dynamics
