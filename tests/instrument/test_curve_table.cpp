// The curve table (/curve/*): one field table drives the writer, the reader and the JSON.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "instrument/curve_table.hpp"

namespace vekta::instrument {
namespace {
namespace fs = std::filesystem;

fs::path temp_file(const std::string& stem) {
  return fs::temp_directory_path() / (stem + "_" + std::to_string(::getpid()) + ".h5");
}

/// Rows whose every field has its own value, so that a field written or read into another's
/// place shows.
std::vector<CurveRow> distinct_rows() {
  std::vector<CurveRow> rows(3);
  for (size_t k = 0; k < rows.size(); ++k) {
    double v = 1.0 + 100.0 * static_cast<double>(k);
    for (const CurveField& f : kCurveFields) rows[k].*f.member = (v += 1.0);
  }
  return rows;
}

std::vector<std::string> all_names() {
  std::vector<std::string> names;
  for (const CurveField& f : kCurveFields) names.emplace_back(f.name);
  return names;
}

TEST(CurveTable, FieldNamesAreDistinctAndCoverTheRow) {
  std::set<std::string> names;
  for (const CurveField& f : kCurveFields) names.insert(f.name);
  EXPECT_EQ(names.size(), std::size(kCurveFields));
  for (const CurveField& f : kCurveFields)
    for (const CurveField& g : kCurveFields)
      if (&f != &g) {
        EXPECT_NE(f.member, g.member) << f.name << " and " << g.name;
      }
  // Every member is a field: the row is all doubles, one per field.
  EXPECT_EQ(sizeof(CurveRow), std::size(kCurveFields) * sizeof(double));
}

// The /curve column names as 49dead2 wrote them, each with its member, written independently of
// kCurveFields: a swapped name or member would read the shipped master curves wrongly.
TEST(CurveTable, NamesAndMembersAreTheFilesOfBefore) {
  const std::vector<std::pair<std::string, double CurveRow::*>> expected = {
      {"shear_stress_Pa", &CurveRow::shear_stress_Pa},
      {"G_s_uN_per_m", &CurveRow::G_s_uN_per_m},
      {"capillary_number", &CurveRow::capillary_number},
      {"viscosity_ratio", &CurveRow::viscosity_ratio},
      {"swollen", &CurveRow::swollen},
      {"D_xy_mean", &CurveRow::D_xy_mean},
      {"D_xy_range", &CurveRow::D_xy_range},
      {"EI_diffraction", &CurveRow::EI_diffraction},
      {"D_xy_p05", &CurveRow::D_xy_p05},
      {"D_xy_p95", &CurveRow::D_xy_p95},
      {"period_s", &CurveRow::period_s},
      {"tank_treading_Hz", &CurveRow::tank_treading_Hz},
      {"converged", &CurveRow::converged},
      {"mesh_points", &CurveRow::mesh_points},
      {"wall_seconds", &CurveRow::wall_seconds},
  };
  ASSERT_EQ(std::size(kCurveFields), expected.size());
  for (const auto& [name, member] : expected) {
    const CurveField* f = nullptr;
    for (const CurveField& g : kCurveFields)
      if (name == g.name) f = &g;
    ASSERT_NE(f, nullptr) << name;
    EXPECT_EQ(f->member, member) << name;
  }
}

TEST(CurveTable, WrittenTableReadsBackFieldByField) {
  const fs::path path = temp_file("vekta_curve_table");
  const std::vector<CurveRow> rows = distinct_rows();
  {
    io::H5File h5(path.string(), io::H5File::Mode::create);
    write_curve_table(h5, rows);
  }
  const io::H5File h5(path.string(), io::H5File::Mode::read_only);
  for (const CurveField& f : kCurveFields)
    EXPECT_TRUE(h5.exists(std::string("/curve/") + f.name)) << f.name;
  const std::vector<CurveRow> back = read_curve_table(h5, path.string(), all_names());
  ASSERT_EQ(back.size(), rows.size());
  for (size_t k = 0; k < rows.size(); ++k)
    for (const CurveField& f : kCurveFields)
      EXPECT_EQ(back[k].*f.member, rows[k].*f.member) << f.name;
  fs::remove(path);
}

TEST(CurveTable, MissingColumnIsAnInputErrorWhenNeededAndReadsAsZeroOtherwise) {
  const fs::path path = temp_file("vekta_curve_table_missing");
  const std::vector<CurveRow> rows = distinct_rows();
  for (const CurveField& f : kCurveFields) {
    {
      io::H5File h5(path.string(), io::H5File::Mode::create);
      for (const CurveField& g : kCurveFields) {
        if (&g == &f) continue;
        std::vector<double> column;
        for (const CurveRow& row : rows) column.push_back(row.*g.member);
        h5.write_doubles(std::string("/curve/") + g.name, column.data(), {column.size()});
      }
    }
    const io::H5File h5(path.string(), io::H5File::Mode::read_only);
    try {
      read_curve_table(h5, path.string(), all_names());
      ADD_FAILURE() << f.name << " is needed but its absence was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), std::string("/curve/") + f.name);
      EXPECT_EQ(e.file(), path.string());
    }
    const std::vector<CurveRow> back = read_curve_table(h5, path.string(), {});
    ASSERT_EQ(back.size(), rows.size()) << f.name;
    for (size_t k = 0; k < rows.size(); ++k) {
      EXPECT_EQ(back[k].*f.member, 0.0) << f.name;
      for (const CurveField& g : kCurveFields)
        if (&g != &f) {
          EXPECT_EQ(back[k].*g.member, rows[k].*g.member) << g.name << " without " << f.name;
        }
    }
  }
  fs::remove(path);
}

TEST(CurveTable, NeedingAFieldThatIsNotOneIsAProgrammingError) {
  const fs::path path = temp_file("vekta_curve_table_unknown");
  {
    io::H5File h5(path.string(), io::H5File::Mode::create);
    write_curve_table(h5, distinct_rows());
  }
  const io::H5File h5(path.string(), io::H5File::Mode::read_only);
  EXPECT_THROW(read_curve_table(h5, path.string(), {"D_xy_median"}), std::invalid_argument);
  fs::remove(path);
}

TEST(CurveTable, ColumnOfAnotherLengthIsAnInputError) {
  const fs::path path = temp_file("vekta_curve_table_length");
  {
    io::H5File h5(path.string(), io::H5File::Mode::create);
    write_curve_table(h5, distinct_rows());
    const std::vector<double> two{1.0, 2.0};
    h5.replace_doubles("/curve/D_xy_mean", two.data(), {2});
  }
  const io::H5File h5(path.string(), io::H5File::Mode::read_only);
  try {
    read_curve_table(h5, path.string(), {});
    ADD_FAILURE() << "a 2-row column in a 3-row table was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "/curve/D_xy_mean");
    EXPECT_EQ(e.value(), "2 rows");
  }
  fs::remove(path);
}

TEST(CurveTable, JsonHasEveryFieldWithItsKind) {
  CurveRow row = distinct_rows()[0];
  row.converged = 1.0;
  row.swollen = 0.0;
  row.mesh_points = 6.0;
  const nlohmann::json j = curve_row_json(row);
  EXPECT_EQ(j.size(), std::size(kCurveFields));
  for (const CurveField& f : kCurveFields) ASSERT_TRUE(j.contains(f.name)) << f.name;
  EXPECT_EQ(j.at("converged"), true);
  EXPECT_EQ(j.at("swollen"), false);
  EXPECT_TRUE(j.at("mesh_points").is_number_integer());
  EXPECT_EQ(j.at("mesh_points"), 6);
  EXPECT_EQ(j.at("D_xy_mean").get<double>(), row.D_xy_mean);
}

TEST(CurveTable, RowOfACaseConvertsTheSteadyStateToInstrumentUnits) {
  CaseResult r;
  r.c.shear_stress_Pa = 3.0;
  r.c.G_s_uN_per_m = 2.43;
  r.c.capillary_number = 3.48;
  r.c.viscosity_ratio = 0.1;
  r.c.geometry = CellGeometry::swollen;
  r.c.shear_rate_per_s = 100.0;
  r.c.time_unit_s = 0.01;
  r.steady.period = 8.0;
  r.steady.tank_treading_frequency = 0.5;
  r.steady.converged = true;
  r.steady.D_xy_mean = 0.3;
  r.resolution = {10, 6};
  r.wall_seconds = 12.5;
  const CurveRow row = curve_row(r);
  EXPECT_EQ(row.period_s, 8.0 * 0.01);
  EXPECT_EQ(row.tank_treading_Hz, frequency_Hz(0.5, 100.0));
  EXPECT_EQ(row.swollen, 1.0);
  EXPECT_EQ(row.converged, 1.0);
  EXPECT_EQ(row.mesh_points, 6.0);
  EXPECT_EQ(row.D_xy_mean, 0.3);
  EXPECT_EQ(row.wall_seconds, 12.5);
}

}  // namespace
}  // namespace vekta::instrument
