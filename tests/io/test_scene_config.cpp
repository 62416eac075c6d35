#include <gtest/gtest.h>

#include "config/scene_config.hpp"
#include "io/errors.hpp"

using namespace vekta;

namespace {
const char* kGood = R"(
[cell]
shape = "biconcave"
law = "skalak"
C = 1.0
tilt_deg = 20.0
[flow]
type = "shear"
capillary_number = 1.5
viscosity_ratio = 0.1
[mesh]
elements = 10
points = 12
[time]
t_end = 0.0
)";

/// The InputError a bad scene raises; fails the test if none is raised.
InputError error_of(const std::string& text) {
  try {
    config::parse_scene(text, "bad.toml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("", "", "", "");
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}
}  // namespace

TEST(SceneConfig, ParsesTheMinimalSchema) {
  const config::SceneConfig s = config::parse_scene(kGood, "good.toml");
  EXPECT_EQ(s.cell.shape, geometry::ShapeKind::biconcave);
  EXPECT_EQ(s.cell.law, config::LawKind::skalak);
  EXPECT_DOUBLE_EQ(s.flow.capillary_number, 1.5);
  EXPECT_DOUBLE_EQ(s.flow.viscosity_ratio, 0.1);
  EXPECT_EQ(s.mesh.elements, 10);
  EXPECT_EQ(s.mesh.points, 12);
  EXPECT_EQ(s.text, kGood);
}

TEST(SceneConfig, MissingKeysTakeDocumentedDefaults) {
  const config::SceneConfig s = config::parse_scene("[cell]\nshape = \"sphere\"\n", "d.toml");
  EXPECT_EQ(s.cell.law, config::LawKind::skalak);
  EXPECT_DOUBLE_EQ(s.cell.tilt_deg, 20.0);
  EXPECT_EQ(s.mesh.elements, 10);
  EXPECT_DOUBLE_EQ(s.time.t_end, 0.0);
}

// The scene's [solver] defaults are the solver's own: one value each, written in stokes/options.hpp.
TEST(SceneConfig, SolverDefaultsAreTheSolversOwn) {
  const config::SceneConfig s = config::parse_scene("[cell]\nshape = \"sphere\"\n", "d.toml");
  const stokes::BieOptions b;
  EXPECT_EQ(s.solver.gmres_tolerance, b.gmres_tolerance);
  EXPECT_EQ(s.solver.gmres_restart, b.gmres_restart);
  EXPECT_EQ(s.solver.gmres_max_iterations, b.gmres_max_iterations);
  EXPECT_EQ(s.solver.precondition, b.preconditioner == stokes::Preconditioner::lu);
  EXPECT_EQ(s.solver.preconditioner_refresh, b.preconditioner_refresh);
  EXPECT_EQ(s.solver.singular_radial, b.singular_radial);
  EXPECT_EQ(s.solver.singular_angular, b.singular_angular);
  EXPECT_EQ(error_of("[mesh]\npoints = " + std::to_string(stokes::kMaxPoints + 1) + "\n").key(), "[mesh] points");
}

TEST(SceneConfig, UnknownKeyNamesTableKeyAndValue) {
  const InputError e = error_of(replace(kGood, "points = 12", "points = 12\npionts = 3"));
  EXPECT_EQ(e.file(), "bad.toml");
  EXPECT_EQ(e.key(), "[mesh] pionts");
  EXPECT_EQ(e.value(), "3");
}

TEST(SceneConfig, UnknownTableIsRejected) {
  EXPECT_EQ(error_of(std::string(kGood) + "[flwo]\ntype = \"shear\"\n").key(), "flwo");
}

TEST(SceneConfig, WrongTypeIsRejected) {
  const InputError e = error_of(replace(kGood, "capillary_number = 1.5", "capillary_number = \"1.5\""));
  EXPECT_EQ(e.key(), "[flow] capillary_number");
  EXPECT_NE(std::string(e.what()).find("expected a number"), std::string::npos);
}

TEST(SceneConfig, OutOfRangeValuesAreRejected) {
  EXPECT_EQ(error_of(replace(kGood, "viscosity_ratio = 0.1", "viscosity_ratio = 0.0")).key(),
            "[flow] viscosity_ratio");
  EXPECT_EQ(error_of(replace(kGood, "elements = 10", "elements = 8")).key(), "[mesh] elements");
  EXPECT_EQ(error_of(replace(kGood, "points = 12", "points = 40")).key(), "[mesh] points");
  EXPECT_EQ(error_of(replace(kGood, "t_end = 0.0", "t_end = -1.0")).key(), "[time] t_end");
  EXPECT_EQ(error_of(replace(kGood, "points = 12", "points = 12.5")).key(), "[mesh] points");
}

TEST(SceneConfig, UnknownEnumNameIsRejected) {
  const InputError e = error_of(replace(kGood, "\"biconcave\"", "\"torus\""));
  EXPECT_EQ(e.key(), "[cell] shape");
  EXPECT_NE(e.value().find("torus"), std::string::npos);
  EXPECT_EQ(error_of(replace(kGood, "\"skalak\"", "\"hooke\"")).key(), "[cell] law");
  EXPECT_EQ(error_of(replace(kGood, "\"shear\"", "\"poiseuille\"")).key(), "[flow] type");
}

TEST(SceneConfig, SyntaxErrorNamesLine) {
  const InputError e = error_of("[cell]\nshape = \n");
  EXPECT_NE(e.key().find("line 2"), std::string::npos);
}

// Mooney-Rivlin has its own parameter key, psi in [0, 1]; Skalak keeps C.
TEST(SceneConfig, MooneyRivlinReadsPsi) {
  const config::SceneConfig s =
      config::parse_scene(replace(replace(kGood, "\"skalak\"", "\"mooney_rivlin\""), "C = 1.0", "psi = 0.3"), "mr.toml");
  EXPECT_EQ(s.cell.law, config::LawKind::mooney_rivlin);
  EXPECT_EQ(s.cell.psi, 0.3);
  EXPECT_EQ(config::law_parameter(s.cell), 0.3);
  EXPECT_EQ(config::to_json(s)["cell"]["psi"].get<double>(), 0.3);
  EXPECT_FALSE(config::to_json(s)["cell"].contains("C"));
  const config::SceneConfig d = config::parse_scene("[cell]\nlaw = \"mooney_rivlin\"\n", "mr.toml");
  EXPECT_EQ(config::law_parameter(d.cell), 1.0);  // neo-Hookean, as before
  const config::SceneConfig k = config::parse_scene(replace(kGood, "C = 1.0", "C = 2.5"), "sk.toml");
  EXPECT_EQ(config::law_parameter(k.cell), 2.5);
  EXPECT_EQ(config::to_json(k)["cell"]["C"].get<double>(), 2.5);
}

TEST(SceneConfig, MooneyRivlinWithCIsRejectedNamingPsi) {
  const InputError e = error_of(replace(replace(kGood, "\"skalak\"", "\"mooney_rivlin\""), "C = 1.0", "C = 0.5"));
  EXPECT_EQ(e.file(), "bad.toml");
  EXPECT_EQ(e.key(), "[cell] C");
  EXPECT_EQ(e.value(), "0.5");
  EXPECT_NE(std::string(e.what()).find("use psi"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("bad.toml"), std::string::npos) << e.what();
  // psi belongs to Mooney-Rivlin only.
  EXPECT_EQ(error_of(replace(kGood, "C = 1.0", "psi = 0.5")).key(), "[cell] psi");
}

TEST(SceneConfig, MooneyRivlinPsiOutsideUnitIntervalIsRejected) {
  const std::string mr = replace(kGood, "\"skalak\"", "\"mooney_rivlin\"");
  for (const char* bad : {"psi = 1.5", "psi = -0.1"}) {
    const InputError e = error_of(replace(mr, "C = 1.0", bad));
    EXPECT_EQ(e.key(), "[cell] psi");
    EXPECT_NE(std::string(e.what()).find("out of range [0, 1]"), std::string::npos) << e.what();
  }
}
