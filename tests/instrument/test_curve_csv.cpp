#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "instrument/curve_csv.hpp"

using namespace vekta;
using namespace vekta::instrument;

namespace {
const char* kGood =
    "# source line one\n"
    "# source line two\n"
    "shear_stress_Pa,EI,EI_sd\n"
    "0.30,0.1034,0.0057\n"
    "0.53,0.1687,0.0094\n";

InputError error_of(const std::string& text) {
  try {
    parse_curve_csv(text, "bad.csv");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("", "", "", "");
}
}  // namespace

TEST(CurveCsv, ReadsCommentsHeaderAndRows) {
  const MeasuredCurve c = parse_curve_csv(kGood, "good.csv");
  ASSERT_EQ(c.comment_lines.size(), 2u);
  EXPECT_EQ(c.comment_lines[1], " source line two");
  EXPECT_EQ(c.sd_column, "EI_sd");
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_DOUBLE_EQ(c.points[1].shear_stress_Pa, 0.53);
  EXPECT_DOUBLE_EQ(c.points[1].EI, 0.1687);
  EXPECT_DOUBLE_EQ(*c.points[1].EI_sd, 0.0094);
  EXPECT_EQ(c.points[1].line, 5);
}

TEST(CurveCsv, AcceptsEIerrAndNoSdColumn) {
  const MeasuredCurve a = parse_curve_csv("shear_stress_Pa,EI,EI_err\n1,0.2,0.01\n", "a.csv");
  EXPECT_EQ(a.sd_column, "EI_err");
  EXPECT_DOUBLE_EQ(*a.points[0].EI_sd, 0.01);
  const MeasuredCurve b = parse_curve_csv("EI,shear_stress_Pa\r\n0.2,1\r\n", "b.csv");
  EXPECT_FALSE(b.has_sd());
  EXPECT_DOUBLE_EQ(b.points[0].shear_stress_Pa, 1.0);
  EXPECT_FALSE(b.points[0].EI_sd.has_value());
}

TEST(CurveCsv, ReadsEveryShippedCurve) {
  for (const char* name : {"lorrca_healthy_blank_2024.csv", "ektacytometry_healthy_czaja.csv",
                           "tran_son_tay_1984_young_ei.csv"}) {
    const MeasuredCurve c =
        read_curve_csv(std::string(VEKTA_SOURCE_DIR) + "/data/published/" + name);
    EXPECT_GE(c.points.size(), 5u) << name;
    EXPECT_TRUE(c.has_sd()) << name;
    EXPECT_FALSE(c.comment_lines.empty()) << name;
  }
}

TEST(CurveCsv, MissingColumnNamesTheHeaderLine) {
  const InputError e = error_of("# c\nshear_stress_Pa,EI_sd\n1,0.1\n");
  EXPECT_EQ(e.file(), "bad.csv");
  EXPECT_EQ(e.key(), "line 2");
  EXPECT_NE(std::string(e.what()).find("missing column EI"), std::string::npos);
  EXPECT_EQ(error_of("EI\n0.1\n").key(), "line 1");
}

TEST(CurveCsv, UnknownColumnIsAnError) {
  const InputError e = error_of("shear_stress_Pa,EI,EI_sem\n1,0.1,0.01\n");
  EXPECT_EQ(e.value(), "EI_sem");
}

TEST(CurveCsv, NonNumericValueNamesLineColumnAndValue) {
  const InputError e = error_of("shear_stress_Pa,EI\n1,0.1\n2,abc\n");
  EXPECT_EQ(e.key(), "line 3, column EI");
  EXPECT_EQ(e.value(), "abc");
  EXPECT_EQ(error_of("shear_stress_Pa,EI\n1.5x,0.1\n").value(), "1.5x");
  EXPECT_EQ(error_of("shear_stress_Pa,EI\n,0.1\n").value(), "(empty)");
}

TEST(CurveCsv, NonPositiveStressIsAnError) {
  EXPECT_EQ(error_of("shear_stress_Pa,EI\n0,0.1\n").key(), "line 2, column shear_stress_Pa");
  EXPECT_EQ(error_of("shear_stress_Pa,EI\n-1,0.1\n").value(), "-1");
}

TEST(CurveCsv, NonPositiveSdAndImpossibleEIAreErrors) {
  EXPECT_EQ(error_of("shear_stress_Pa,EI,EI_sd\n1,0.1,0\n").key(), "line 2, column EI_sd");
  EXPECT_EQ(error_of("shear_stress_Pa,EI\n1,1.2\n").key(), "line 2, column EI");
}

TEST(CurveCsv, WrongFieldCountIsAnError) {
  EXPECT_EQ(error_of("shear_stress_Pa,EI,EI_sd\n1,0.1\n").key(), "line 2");
}

TEST(CurveCsv, EmptyFileIsAnError) {
  EXPECT_EQ(error_of("").key(), "(file)");
  EXPECT_EQ(error_of("# only comments\n\n").key(), "(file)");
  EXPECT_NE(std::string(error_of("shear_stress_Pa,EI\n").what()).find("no data rows"),
            std::string::npos);
}

TEST(CurveCsv, DuplicateStressNamesBothLines) {
  const InputError e = error_of("shear_stress_Pa,EI\n1,0.1\n2,0.2\n1.0,0.15\n");
  EXPECT_EQ(e.key(), "line 4, column shear_stress_Pa");
  EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos);
}

TEST(CurveCsv, MissingFileIsAnError) {
  EXPECT_THROW(read_curve_csv("/nonexistent/curve.csv"), InputError);
}
