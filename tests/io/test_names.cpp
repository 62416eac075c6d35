// The name tables (core/names.hpp): every table reads back what it writes, names are distinct,
// and an unknown name is an InputError naming the file, the key, the value and the allowed names.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "analysis/oscillation.hpp"
#include "config/scene_config.hpp"
#include "core/errors.hpp"
#include "core/names.hpp"
#include "core/units.hpp"
#include "dynamics/simulation.hpp"
#include "geometry/reference_shape.hpp"
#include "instrument/protocol_config.hpp"
#include "instrument/protocol_run.hpp"
#include "instrument/units_conversion.hpp"
#ifdef VEKTA_HAVE_RENDER
#include "render/results_file.hpp"
#include "render/views.hpp"
#endif

using namespace vekta;

namespace {

enum class Colour { red, green, blue };
constexpr auto kColours =
    names::table<Colour>({{Colour::red, "red"}, {Colour::green, "green"}, {Colour::blue, "blue"}});

// Usable at compile time.
static_assert(names::name_of(kColours, Colour::green) == "green");
static_assert(*names::find(kColours, "blue") == Colour::blue);
static_assert(!names::find(kColours, "mauve").has_value());

/// Every entry round-trips both ways and no name or value is listed twice.
template <class E, std::size_t N>
void expect_round_trip(const names::NameTable<E, N>& t, const char* what) {
  std::set<std::string> seen_names;
  std::set<E> seen_values;
  for (const auto& [value, name] : t.entries) {
    EXPECT_FALSE(name.empty()) << what;
    EXPECT_EQ(names::name_of(t, value), name) << what;
    EXPECT_EQ(names::find(t, name), value) << what << ": " << name;
    EXPECT_EQ(names::value_of(t, name, "f.toml", "key"), value) << what;
    EXPECT_TRUE(seen_names.insert(std::string(name)).second) << what << ": " << name << " twice";
    EXPECT_TRUE(seen_values.insert(value).second) << what << ": a value twice";
  }
}

InputError error_of(const std::string& name) {
  try {
    names::value_of(kColours, name, "paint.toml", "[wall] colour");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << name;
  return InputError("", "", "", "");
}

}  // namespace

TEST(Names, EveryTableRoundTrips) {
  expect_round_trip(kColours, "colours");
  expect_round_trip(geometry::kShapeNames, "shape");
  expect_round_trip(units::kErythrocyteLengthNames, "length unit");
  expect_round_trip(mechanics::kLawNames, "law");
  expect_round_trip(config::kFlowNames, "flow");
  expect_round_trip(config::kPrestressModeNames, "prestress mode");
  expect_round_trip(config::kAreaControlNames, "area control");
  expect_round_trip(config::kTimeSchemeNames, "time scheme");
  expect_round_trip(config::kStopRuleNames, "stop rule");
  expect_round_trip(config::kSymmetryNames, "symmetry");
  expect_round_trip(config::kPreconditionerNames, "preconditioner");
  expect_round_trip(config::kHingeReferenceNames, "hinge reference");
  expect_round_trip(analysis::kSteadyTestNames, "steady test");
  expect_round_trip(analysis::kRegimeNames, "regime");
  expect_round_trip(instrument::kCellGeometryNames, "cell geometry");
  expect_round_trip(instrument::kInstrumentNames, "instrument");
  expect_round_trip(dynamics::kRunStatusNames, "run status");
  expect_round_trip(instrument::kCaseStatusNames, "case status");
#ifdef VEKTA_HAVE_RENDER
  expect_round_trip(render::kViewNames, "view");
  expect_round_trip(render::kColorFieldNames, "color field");
#endif
}

// The names are the ones files and scripts already use.
TEST(Names, NamesAreTheEstablishedOnes) {
  EXPECT_EQ(mechanics::to_string(mechanics::LawKind::mooney_rivlin), "mooney_rivlin");
  EXPECT_EQ(config::to_string(config::SymmetryMode::automatic), "auto");
  EXPECT_EQ(names::name_of(config::kPreconditionerNames, true), "lu");
  EXPECT_EQ(geometry::to_string(geometry::ShapeKind::biconcave_swollen), "biconcave_swollen");
  EXPECT_EQ(units::to_string(units::ErythrocyteLength::R0), "R0");
  EXPECT_EQ(analysis::to_string(analysis::Regime::tank_treading), "tank_treading");
  EXPECT_EQ(analysis::to_string(analysis::SteadyTest::means), "means");
  EXPECT_EQ(instrument::to_string(instrument::InstrumentKind::rheoscope), "rheoscope");
#ifdef VEKTA_HAVE_RENDER
  EXPECT_EQ(render::to_string(render::View::three_d), "3d");
#endif
}

TEST(Names, UnknownNameIsAnInputErrorNamingKeyValueAndAllowedNames) {
  const InputError e = error_of("mauve");
  EXPECT_EQ(e.file(), "paint.toml");
  EXPECT_EQ(e.key(), "[wall] colour");
  EXPECT_EQ(e.value(), "mauve");
  EXPECT_EQ(std::string(e.what()),
            "paint.toml: [wall] colour = mauve: expected \"red\", \"green\" or \"blue\"");
  EXPECT_EQ(names::allowed(config::kAreaControlNames), "\"constraint\" or \"pid\"");
  // Names are case-sensitive, as TOML strings are.
  EXPECT_EQ(error_of("Red").value(), "Red");
}

// Through a scene: the message keeps the TOML text of the value (io::toml_value_text) and lists
// the allowed names.
TEST(Names, SceneChoiceNamesFileKeyValueAndAllowedNames) {
  try {
    config::parse_scene("[time]\nscheme = \"euler\"\n", "s.toml");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "[time] scheme");
    EXPECT_EQ(e.value(), "'euler'");  // toml++ writes a string value as a literal string
    EXPECT_EQ(std::string(e.what()),
              "s.toml: [time] scheme = 'euler': expected \"rk4\", \"adaptive\" or \"rkc\"");
  }
}
