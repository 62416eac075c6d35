#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "instrument/protocol_config.hpp"
#include "instrument_tolerances.hpp"

using namespace vekta;
using namespace vekta::instrument;

namespace {
const char* kGood = R"(
[protocol]
name = "test"
instrument = "ektacytometer"
[medium]
viscosity_mPa_s = 30.0
[cell]
geometry = "normal"
viscosity_ratio = 0.1
G_s_uN_per_m = [2.43, 5.0]
[sweep]
shear_stress_Pa = [0.3, 3.0, 30.0]
[accuracy]
D_xy_abs_tol = 0.005
[model]
length_unit = "a_eq"
[output]
images = false
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  if (at == std::string::npos) ADD_FAILURE() << "not in the good protocol: " << from;
  s.replace(at, from.size(), to);
  return s;
}

InputError error_of(const std::string& text) {
  try {
    parse_protocol(text, "bad.toml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("", "", "", "");
}

std::string shipped(const std::string& name) {
  return std::string(VEKTA_SOURCE_DIR) + "/protocols/" + name;
}
}  // namespace

TEST(ProtocolConfig, ReadsEveryKey) {
  const ProtocolConfig p = parse_protocol(kGood, "good.toml");
  EXPECT_EQ(p.name, "test");
  EXPECT_EQ(p.instrument, InstrumentKind::ektacytometer);
  EXPECT_DOUBLE_EQ(p.medium.viscosity_mPa_s, 30.0);
  ASSERT_EQ(p.cell.G_s_uN_per_m.size(), 2u);
  EXPECT_DOUBLE_EQ(p.cell.viscosity_ratio, 0.1);
  EXPECT_FALSE(p.cell.cytoplasm_viscosity_mPa_s.has_value());
  EXPECT_EQ(p.sweep.shear_stress_Pa.size(), 3u);
  EXPECT_FALSE(p.rheoscope.has_value());
  EXPECT_EQ(p.model.length_unit, units::ErythrocyteLength::a_eq);
}

TEST(ProtocolConfig, DefaultsOfAnEmptyFile) {
  const ProtocolConfig p = parse_protocol("", "dir/empty.toml");
  EXPECT_EQ(p.name, "empty");
  EXPECT_DOUBLE_EQ(p.medium.viscosity_mPa_s, 30.0);
  EXPECT_DOUBLE_EQ(p.cell.viscosity_ratio, 0.1);
  EXPECT_EQ(p.cell.geometries, std::vector<CellGeometry>{CellGeometry::normal});
  EXPECT_EQ(p.cell.G_s_uN_per_m, std::vector<double>{2.43});
  EXPECT_EQ(p.sweep.shear_stress_Pa.size(), 9u);
  EXPECT_DOUBLE_EQ(p.accuracy.D_xy_abs_tol, 0.005);
  EXPECT_FALSE(p.output.images);
  EXPECT_DOUBLE_EQ(p.model.C, 1.0);  // the dissertation's membrane model
  EXPECT_EQ(p.model.prestress_form, mechanics::PrestressForm::stretch);
}

TEST(ProtocolConfig, MembraneModelKeys) {
  const ProtocolConfig p =
      parse_protocol(replace(kGood, "length_unit = \"a_eq\"",
                             "length_unit = \"a_eq\"\nC = 100.0\nprestress_form = \"tension\""),
                     "good.toml");
  EXPECT_DOUBLE_EQ(p.model.C, 100.0);
  EXPECT_EQ(p.model.prestress_form, mechanics::PrestressForm::tension);
  const InputError form = error_of(replace(kGood, "length_unit = \"a_eq\"",
                                           "length_unit = \"a_eq\"\nprestress_form = \"area\""));
  EXPECT_EQ(form.key(), "[model] prestress_form");
  const InputError c =
      error_of(replace(kGood, "length_unit = \"a_eq\"", "length_unit = \"a_eq\"\nC = -1.0"));
  EXPECT_EQ(c.key(), "[model] C");
}

TEST(ProtocolConfig, CytoplasmViscositySetsTheRatio) {
  const ProtocolConfig p = parse_protocol(
      "[medium]\nviscosity_mPa_s = 35.0\n[cell]\ncytoplasm_viscosity_mPa_s = 10.0\n", "t.toml");
  EXPECT_NEAR(p.cell.viscosity_ratio, 10.0 / 35.0, tol::kConversionQuotient);
  EXPECT_DOUBLE_EQ(*p.cell.cytoplasm_viscosity_mPa_s, 10.0);
}

TEST(ProtocolConfig, ScalarGsAndGeometryList) {
  const ProtocolConfig p =
      parse_protocol("[cell]\nG_s_uN_per_m = 4\ngeometry = [\"normal\", \"swollen\"]\n", "t.toml");
  EXPECT_EQ(p.cell.G_s_uN_per_m, std::vector<double>{4.0});
  ASSERT_EQ(p.cell.geometries.size(), 2u);
  EXPECT_EQ(p.cell.geometries[1], CellGeometry::swollen);
}

TEST(ProtocolConfig, ExpandCasesOrdersStressInnermost) {
  const std::vector<Case> cases = expand_cases(parse_protocol(kGood, "good.toml"));
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[4].index, 4);
  EXPECT_DOUBLE_EQ(cases[4].G_s_uN_per_m, 5.0);
  EXPECT_DOUBLE_EQ(cases[4].shear_stress_Pa, 3.0);
  EXPECT_NEAR(cases[1].capillary_number, 3.0 * 2.8215 / 2.43, tol::kCaOfQuotedAeq);
  EXPECT_NEAR(cases[1].shear_rate_per_s, 100.0, tol::kShearRate);
  EXPECT_NEAR(cases[1].time_unit_s, 0.01, tol::kConversionQuotient);
  EXPECT_DOUBLE_EQ(cases[1].viscosity_ratio, 0.1);
}

TEST(ProtocolConfig, ShippedProtocolsParse) {
  for (const char* name : {"lorca_standard.toml", "dodson_fig6_8.toml", "tran_son_tay_1984.toml",
                           "dobbe_rheoscope.toml", "demo.toml"}) {
    SCOPED_TRACE(name);
    const ProtocolConfig p = load_protocol(shipped(name));
    EXPECT_FALSE(p.text.empty());
    EXPECT_FALSE(expand_cases(p).empty());
  }
}

TEST(ProtocolConfig, ShippedDodsonGridIsTheDissertationCa) {
  const std::vector<Case> cases = expand_cases(load_protocol(shipped("dodson_fig6_8.toml")));
  const double grid[] = {1.25, 1.5, 1.75, 2.0, 2.25};
  ASSERT_EQ(cases.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k)
    EXPECT_NEAR(cases[k].capillary_number / grid[k], 1.0, tol::kDodsonGrid);
}

TEST(ProtocolConfig, ShippedLorcaAndTranSonTayValues) {
  const ProtocolConfig lorca = load_protocol(shipped("lorca_standard.toml"));
  EXPECT_EQ(lorca.sweep.shear_stress_Pa.size(), 9u);
  // 3 Pa: eq. 6.3.
  EXPECT_NEAR(expand_cases(lorca)[4].capillary_number, 3.48, tol::kPrinted2Decimals);
  const ProtocolConfig tst = load_protocol(shipped("tran_son_tay_1984.toml"));
  EXPECT_NEAR(tst.cell.viscosity_ratio, 10.0 / 35.0, tol::kConversionQuotient);
  EXPECT_NEAR(expand_cases(tst).front().shear_rate_per_s, 28.6, tol::kShearRate);
  const ProtocolConfig dobbe = load_protocol(shipped("dobbe_rheoscope.toml"));
  ASSERT_TRUE(dobbe.rheoscope.has_value());
  EXPECT_EQ(dobbe.rheoscope->cells, 200);
}

TEST(ProtocolConfig, UnknownKeyNamesTableKeyAndValue) {
  const InputError e = error_of(replace(kGood, "images = false", "imagez = true"));
  EXPECT_EQ(e.file(), "bad.toml");
  EXPECT_EQ(e.key(), "[output] imagez");
  EXPECT_EQ(e.value(), "true");
  EXPECT_EQ(error_of(std::string(kGood) + "[solver]\nx = 1\n").key(), "solver");
  EXPECT_EQ(
      error_of(replace(kGood, "geometry = \"normal\"", "geometry = \"normal\"\nshape = 1")).key(),
      "[cell] shape");
}

TEST(ProtocolConfig, BadInstrumentAndGeometryNames) {
  EXPECT_EQ(error_of(replace(kGood, "\"ektacytometer\"", "\"lorca\"")).key(),
            "[protocol] instrument");
  EXPECT_EQ(error_of(replace(kGood, "\"normal\"", "\"round\"")).key(), "[cell] geometry");
  EXPECT_EQ(error_of(replace(kGood, "\"normal\"", "[\"normal\", \"normal\"]")).key(),
            "[cell] geometry");
  EXPECT_EQ(error_of(replace(kGood, "\"a_eq\"", "\"diameter\"")).key(), "[model] length_unit");
}

TEST(ProtocolConfig, ViscosityRatioAndCytoplasmAreExclusive) {
  const InputError e = error_of(replace(kGood, "viscosity_ratio = 0.1",
                                        "viscosity_ratio = 0.1\ncytoplasm_viscosity_mPa_s = 6"));
  EXPECT_EQ(e.key(), "[cell] cytoplasm_viscosity_mPa_s");
  EXPECT_EQ(error_of(replace(kGood, "viscosity_ratio = 0.1", "viscosity_ratio = 0")).key(),
            "[cell] viscosity_ratio");
  EXPECT_EQ(error_of(replace(kGood, "viscosity_mPa_s = 30.0", "viscosity_mPa_s = -1")).key(),
            "[medium] viscosity_mPa_s");
}

TEST(ProtocolConfig, BadShearStresses) {
  EXPECT_EQ(error_of(replace(kGood, "[0.3, 3.0, 30.0]", "[3.0, 0.3]")).key(),
            "[sweep] shear_stress_Pa");
  EXPECT_EQ(error_of(replace(kGood, "[0.3, 3.0, 30.0]", "[0.0, 3.0]")).key(),
            "[sweep] shear_stress_Pa");
  EXPECT_EQ(error_of(replace(kGood, "[0.3, 3.0, 30.0]", "[]")).key(), "[sweep] shear_stress_Pa");
  EXPECT_EQ(error_of(replace(kGood, "[0.3, 3.0, 30.0]", "[\"3 Pa\"]")).value(), "[ '3 Pa' ]");
}

TEST(ProtocolConfig, BadShearModuli) {
  EXPECT_EQ(error_of(replace(kGood, "[2.43, 5.0]", "[2.43, 2.43]")).key(), "[cell] G_s_uN_per_m");
  EXPECT_EQ(error_of(replace(kGood, "[2.43, 5.0]", "[0]")).key(), "[cell] G_s_uN_per_m");
  EXPECT_EQ(error_of(replace(kGood, "[2.43, 5.0]", "\"soft\"")).key(), "[cell] G_s_uN_per_m");
}

TEST(ProtocolConfig, AccuracyMustBePositive) {
  EXPECT_EQ(error_of(replace(kGood, "D_xy_abs_tol = 0.005", "D_xy_abs_tol = 0")).key(),
            "[accuracy] D_xy_abs_tol");
}

TEST(ProtocolConfig, AnExplicitMeshIsZeroOrAnNbFrom4To16) {
  EXPECT_EQ(parse_protocol(kGood, "good.toml").accuracy.points, 0);  // the resolution rule
  const std::string eight =
      replace(kGood, "D_xy_abs_tol = 0.005", "D_xy_abs_tol = 0.005\npoints = 8");
  EXPECT_EQ(parse_protocol(eight, "eight.toml").accuracy.points, 8);
  for (const std::string value : {"3", "17", "-1", "8.5"}) {
    const InputError e = error_of(replace(eight, "points = 8", "points = " + value));
    EXPECT_EQ(e.key(), "[accuracy] points") << value;
    EXPECT_EQ(e.file(), "bad.toml") << value;
    EXPECT_EQ(e.value(), value) << value;
  }
}

TEST(ProtocolConfig, AHingePenaltyIsANumberFrom0To100AndUnsetByDefault) {
  EXPECT_FALSE(parse_protocol(kGood, "good.toml").accuracy.hinge_penalty.has_value());
  const std::string set =
      replace(kGood, "D_xy_abs_tol = 0.005", "D_xy_abs_tol = 0.005\nhinge_penalty = 0.5");
  EXPECT_EQ(parse_protocol(set, "set.toml").accuracy.hinge_penalty, 0.5);
  for (const double bound : {0.0, 100.0})  // off, and the scene's largest
    EXPECT_EQ(parse_protocol(
                  replace(set, "hinge_penalty = 0.5", "hinge_penalty = " + std::to_string(bound)),
                  "set.toml")
                  .accuracy.hinge_penalty,
              bound);
  for (const std::string value : {"-1.0", "101.0", "'high'"}) {
    const InputError e = error_of(replace(set, "hinge_penalty = 0.5", "hinge_penalty = " + value));
    EXPECT_EQ(e.key(), "[accuracy] hinge_penalty") << value;
    EXPECT_EQ(e.file(), "bad.toml") << value;
    EXPECT_EQ(e.value(), value) << value;
  }
}

TEST(ProtocolConfig, RheoscopeTableOnlyForTheRheoscope) {
  const std::string rheo = std::string(kGood) + "[rheoscope]\ncells = 50\n";
  EXPECT_EQ(error_of(rheo).key(), "rheoscope");
  const std::string ok = replace(rheo, "\"ektacytometer\"", "\"rheoscope\"");
  EXPECT_EQ(parse_protocol(ok, "ok.toml").rheoscope->cells, 50);
  EXPECT_EQ(error_of(replace(ok, "cells = 50", "cells = 0")).key(), "[rheoscope] cells");
  EXPECT_EQ(error_of(replace(ok, "cells = 50", "swollen_fraction = 0.3")).key(),
            "[rheoscope] swollen_fraction");
  EXPECT_EQ(error_of(replace(ok, "cells = 50", "G_s_cv = -0.1")).key(), "[rheoscope] G_s_cv");
}

TEST(ProtocolConfig, SyntaxErrorNamesLine) {
  const InputError e = error_of("[medium]\nviscosity_mPa_s = = 3\n");
  EXPECT_EQ(e.key().rfind("line 2", 0), 0u) << e.key();
}
