#include <gtest/gtest.h>

#include "config/scene_config.hpp"
#include "core/errors.hpp"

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
  EXPECT_EQ(s.cell.law, mechanics::LawKind::skalak);
  EXPECT_DOUBLE_EQ(s.flow.capillary_number, 1.5);
  EXPECT_DOUBLE_EQ(s.flow.viscosity_ratio, 0.1);
  EXPECT_EQ(s.mesh.elements, 10);
  EXPECT_EQ(s.mesh.points, 12);
  EXPECT_EQ(s.text, kGood);
}

TEST(SceneConfig, MissingKeysTakeDocumentedDefaults) {
  const config::SceneConfig s = config::parse_scene("[cell]\nshape = \"sphere\"\n", "d.toml");
  EXPECT_EQ(s.cell.law, mechanics::LawKind::skalak);
  EXPECT_DOUBLE_EQ(s.cell.tilt_deg, 20.0);
  EXPECT_EQ(s.mesh.elements, 10);
  EXPECT_DOUBLE_EQ(s.time.t_end, 0.0);
}

// The scene's [solver] and [numerics] defaults are the solver's own: one value each, written in
// stokes/options.hpp.
TEST(SceneConfig, SolverDefaultsAreTheSolversOwn) {
  const config::SceneConfig s = config::parse_scene("[cell]\nshape = \"sphere\"\n", "d.toml");
  const stokes::BieOptions b;
  EXPECT_EQ(s.solver.gmres_tolerance, b.gmres_tolerance);
  EXPECT_EQ(s.numerics.gmres_restart, b.gmres_restart);
  EXPECT_EQ(s.numerics.gmres_max_iterations, b.gmres_max_iterations);
  EXPECT_EQ(s.solver.precondition, b.preconditioner == stokes::Preconditioner::lu);
  EXPECT_EQ(s.numerics.preconditioner_refresh, b.preconditioner_refresh);
  EXPECT_EQ(s.numerics.singular_radial, b.singular_radial);
  EXPECT_EQ(s.numerics.singular_angular, b.singular_angular);
  EXPECT_EQ(s.numerics.deflate, b.deflate_flux);
  EXPECT_EQ(s.solver.response, b.response);
  EXPECT_EQ(s.solver.response, stokes::ResponseSolve::fused);
  EXPECT_EQ(error_of("[mesh]\npoints = " + std::to_string(stokes::kMaxPoints + 1) + "\n").key(),
            "[mesh] points");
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
  const InputError e =
      error_of(replace(kGood, "capillary_number = 1.5", "capillary_number = \"1.5\""));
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
  const config::SceneConfig s = config::parse_scene(
      replace(replace(kGood, "\"skalak\"", "\"mooney_rivlin\""), "C = 1.0", "psi = 0.3"),
      "mr.toml");
  EXPECT_EQ(s.cell.law, mechanics::LawKind::mooney_rivlin);
  EXPECT_EQ(s.cell.psi, 0.3);
  EXPECT_EQ(config::law_parameter(s.cell), 0.3);
  EXPECT_EQ(config::to_json(s)["cell"]["psi"].get<double>(), 0.3);
  EXPECT_FALSE(config::to_json(s)["cell"].contains("C"));
  const config::SceneConfig d = config::parse_scene("[cell]\nlaw = \"mooney_rivlin\"\n", "mr.toml");
  EXPECT_EQ(config::law_parameter(d.cell), 1.0);  // neo-Hookean, as before
  const config::SceneConfig k =
      config::parse_scene(replace(kGood, "C = 1.0", "C = 2.5"), "sk.toml");
  EXPECT_EQ(config::law_parameter(k.cell), 2.5);
  EXPECT_EQ(config::to_json(k)["cell"]["C"].get<double>(), 2.5);
}

TEST(SceneConfig, MooneyRivlinWithCIsRejectedNamingPsi) {
  const InputError e =
      error_of(replace(replace(kGood, "\"skalak\"", "\"mooney_rivlin\""), "C = 1.0", "C = 0.5"));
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

// The expert knobs live in [numerics]; each read there, with its documented default.
TEST(SceneConfig, NumericsTableIsRead) {
  const config::SceneConfig s =
      config::parse_scene(std::string(kGood) +
                              "[numerics]\nstability = 0.25\nprestress_max_dt = "
                              "4e-3\nprestress_max_dt_per_sqrt_ca = 6e-3\n"
                              "gmres_restart = 30\ngmres_max_iterations = "
                              "200\npreconditioner_refresh = 7\ndeflate = false\n"
                              "singular_radial = 10\nsingular_angular = 6\nsmoothing = "
                              "true\nhinge_penalty = 0.1\nhinge_reference = \"flat\"\n"
                              "volume_correction = false\nvolume_drift = 0.05\narea_drift = 0.2\n",
                          "n.toml");
  const config::NumericsConfig& n = s.numerics;
  EXPECT_EQ(n.stability, 0.25);
  EXPECT_EQ(n.prestress_max_dt, 4e-3);
  EXPECT_EQ(n.prestress_max_dt_per_sqrt_ca, 6e-3);
  EXPECT_EQ(n.gmres_restart, 30);
  EXPECT_EQ(n.gmres_max_iterations, 200);
  EXPECT_EQ(n.preconditioner_refresh, 7);
  EXPECT_FALSE(n.deflate);
  EXPECT_EQ(n.singular_radial, 10);
  EXPECT_EQ(n.singular_angular, 6);
  EXPECT_TRUE(n.smoothing);
  EXPECT_EQ(n.hinge_penalty, 0.1);
  EXPECT_FALSE(n.hinge_from_rest);
  EXPECT_FALSE(n.volume_correction);
  EXPECT_EQ(n.volume_drift, 0.05);
  EXPECT_EQ(n.area_drift, 0.2);
  // The resolved record holds them under "numerics".
  const nlohmann::json j = config::to_json(s);
  EXPECT_EQ(j["numerics"]["hinge_penalty"].get<double>(), 0.1);
  EXPECT_EQ(j["numerics"]["hinge_reference"].get<std::string>(), "flat");
  EXPECT_EQ(j["numerics"]["singular_radial"].get<int>(), 10);
  EXPECT_FALSE(j["solver"].contains("hinge_penalty"));
  EXPECT_FALSE(j.contains("monitor"));
  // Erythrocyte defaults: the hinge penalty and the volume correction are on; capsules: off.
  const config::SceneConfig rbc = config::parse_scene(kGood, "rbc.toml");
  EXPECT_EQ(rbc.numerics.hinge_penalty, config::kErythrocyteHingePenalty);
  EXPECT_TRUE(rbc.numerics.volume_correction);
  EXPECT_FALSE(rbc.numerics.hinge_from_rest);  // "flat" (the rest form folds at low Ca)
  const config::SceneConfig sphere = config::parse_scene("[cell]\nshape = \"sphere\"\n", "s.toml");
  EXPECT_EQ(sphere.numerics.hinge_penalty, 0.0);
  EXPECT_FALSE(sphere.numerics.volume_correction);
  EXPECT_EQ(sphere.numerics.stability, 0.5);
  EXPECT_EQ(sphere.numerics.volume_drift, 0.02);
}

// Every key that moved to [numerics] is an error in its old table, saying where it went.
TEST(SceneConfig, MovedKeyNamesWhereItWent) {
  for (const config::MovedKey& m : config::kMovedToNumerics) {
    const std::string value = "0.5";  // rejected before it is read, whatever its type
    const std::string line = std::string(m.key) + " = " + value;
    // kGood has a [time] table already; the others are added.
    const InputError e = error_of(std::string(m.table) == "time"
                                      ? replace(kGood, "t_end = 0.0", "t_end = 0.0\n" + line)
                                      : std::string(kGood) + "[" + m.table + "]\n" + line + "\n");
    EXPECT_EQ(e.file(), "bad.toml");
    EXPECT_EQ(e.key(), std::string("[") + m.table + "] " + m.key);
    EXPECT_EQ(e.value(), value);
    EXPECT_NE(std::string(e.what()).find(std::string("moved to [numerics] ") + m.numerics_key),
              std::string::npos)
        << e.what();
  }
  const InputError e = error_of(replace(kGood, "t_end = 0.0", "t_end = 0.0\nstability = 0.25"));
  EXPECT_EQ(std::string(e.what()),
            "bad.toml: [time] stability = 0.25: moved to [numerics] stability");
  EXPECT_NE(std::string(error_of(std::string(kGood) + "[prestress]\nmax_dt = 5e-3\n").what())
                .find("moved to [numerics] prestress_max_dt"),
            std::string::npos);
  // The [monitor] table is gone, whatever it holds.
  EXPECT_EQ(error_of(std::string(kGood) + "[monitor]\n").key(), "monitor");
  // The user-facing keys of [solver] stay there.
  EXPECT_EQ(config::parse_scene(std::string(kGood) +
                                    "[solver]\ngmres_tolerance = 1e-8\nsymmetry = \"none\"\n"
                                    "preconditioner = \"none\"\n",
                                "ok.toml")
                .solver.gmres_tolerance,
            1e-8);
  // [solver] response: the old path by name, recorded in the resolved scene; a bad value names
  // the key.
  const config::SceneConfig seq =
      config::parse_scene(std::string(kGood) + "[solver]\nresponse = \"sequential\"\n", "ok.toml");
  EXPECT_EQ(seq.solver.response, stokes::ResponseSolve::sequential);
  EXPECT_EQ(config::to_json(seq)["solver"]["response"].get<std::string>(), "sequential");
  EXPECT_EQ(error_of(std::string(kGood) + "[solver]\nresponse = \"paired\"\n").key(),
            "[solver] response");
}

// [cell] bending_modulus and [prestress] form: defaults (off, "stretch"), values, and the
// errors: a negative modulus, an unknown form, and the PID with the tension form (its gains are
// for the stretch form). With the tension form α is a tension, so its range is wider.
TEST(SceneConfig, BendingAndPrestressForm) {
  const config::SceneConfig d = config::parse_scene(kGood, "good.toml");
  EXPECT_EQ(d.cell.bending_modulus, 0.0);
  EXPECT_EQ(d.prestress.form, mechanics::PrestressForm::stretch);
  const config::SceneConfig s =
      config::parse_scene(replace(kGood, "C = 1.0", "C = 1.0\nbending_modulus = 0.01") +
                              "[prestress]\nform = \"tension\"\nmode = \"fixed\"\nalpha = 5.0\n",
                          "good.toml");
  EXPECT_DOUBLE_EQ(s.cell.bending_modulus, 0.01);
  EXPECT_EQ(s.prestress.form, mechanics::PrestressForm::tension);
  EXPECT_DOUBLE_EQ(s.prestress.alpha, 5.0);
  EXPECT_EQ(config::to_json(s)["prestress"]["form"], "tension");
  EXPECT_EQ(config::to_json(s)["cell"]["bending_modulus"], 0.01);
  EXPECT_EQ(error_of(replace(kGood, "C = 1.0", "C = 1.0\nbending_modulus = -1.0")).key(),
            "[cell] bending_modulus");
  EXPECT_EQ(error_of(std::string(kGood) + "[prestress]\nform = \"area\"\n").key(),
            "[prestress] form");
  EXPECT_EQ(error_of(std::string(kGood) + "[prestress]\nmode = \"fixed\"\nalpha = 5.0\n").key(),
            "[prestress] alpha");
  EXPECT_EQ(error_of(std::string(kGood) + "[prestress]\nform = \"tension\"\ncontroller = \"pid\"\n")
                .key(),
            "[prestress] controller");
}
