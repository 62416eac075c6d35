#include "instrument/curve_csv.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/errors.hpp"

namespace vekta::instrument {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(trim(field));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::string where(int line, const std::string& column) {
  return "line " + std::to_string(line) + (column.empty() ? "" : ", column " + column);
}

/// Column positions of the header row.
struct Columns {
  int stress = -1, ei = -1, sd = -1;
  std::string sd_name;
  std::size_t count = 0;
};

Columns parse_header(const std::vector<std::string>& names, const std::string& file, int line) {
  Columns c;
  c.count = names.size();
  for (std::size_t k = 0; k < names.size(); ++k) {
    const int i = static_cast<int>(k);
    const std::string& n = names[k];
    if (n == "shear_stress_Pa" && c.stress < 0) {
      c.stress = i;
    } else if (n == "EI" && c.ei < 0) {
      c.ei = i;
    } else if ((n == "EI_sd" || n == "EI_err") && c.sd < 0) {
      c.sd = i;
      c.sd_name = n;
    } else {
      throw InputError(file, where(line, ""), n,
                       "unknown or repeated column (expected shear_stress_Pa,EI[,EI_sd])");
    }
  }
  if (c.stress < 0) throw InputError(file, where(line, ""), "", "missing column shear_stress_Pa");
  if (c.ei < 0) throw InputError(file, where(line, ""), "", "missing column EI");
  return c;
}

double parse_number(const std::string& text, const std::string& file, int line,
                    const std::string& column) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || !std::isfinite(v))
    throw InputError(file, where(line, column), text.empty() ? "(empty)" : text,
                     "expected a finite number");
  return v;
}

CurvePoint parse_row(const std::vector<std::string>& f, const Columns& c, const std::string& file,
                     int line) {
  if (f.size() != c.count)
    throw InputError(file, where(line, ""), std::to_string(f.size()) + " fields",
                     "expected " + std::to_string(c.count) + " fields");
  CurvePoint p;
  p.line = line;
  p.shear_stress_Pa = parse_number(f[c.stress], file, line, "shear_stress_Pa");
  if (p.shear_stress_Pa <= 0.0)
    throw InputError(file, where(line, "shear_stress_Pa"), f[c.stress], "must be > 0");
  p.EI = parse_number(f[c.ei], file, line, "EI");
  if (std::abs(p.EI) >= 1.0)
    throw InputError(file, where(line, "EI"), f[c.ei], "an elongation index lies in (-1, 1)");
  if (c.sd >= 0) {
    p.EI_sd = parse_number(f[c.sd], file, line, c.sd_name);
    if (*p.EI_sd <= 0.0) throw InputError(file, where(line, c.sd_name), f[c.sd], "must be > 0");
  }
  return p;
}

}  // namespace

MeasuredCurve parse_curve_csv(const std::string& text, const std::string& label) {
  MeasuredCurve curve;
  curve.source_path = label;
  std::stringstream ss(text);
  std::string raw;
  std::optional<Columns> columns;
  std::map<double, int> line_of_stress;
  for (int line = 1; std::getline(ss, raw); ++line) {
    const std::string s = trim(raw);
    if (s.empty()) continue;
    if (s.front() == '#') {
      if (!columns) curve.comment_lines.push_back(s.substr(1));
      continue;
    }
    const std::vector<std::string> fields = split_fields(s);
    if (!columns) {
      columns = parse_header(fields, label, line);
      curve.sd_column = columns->sd_name;
      continue;
    }
    CurvePoint p = parse_row(fields, *columns, label, line);
    const auto [it, inserted] = line_of_stress.emplace(p.shear_stress_Pa, line);
    if (!inserted)
      throw InputError(label, where(line, "shear_stress_Pa"), fields[columns->stress],
                       "repeats the stress of line " + std::to_string(it->second));
    curve.points.push_back(p);
  }
  if (!columns) throw InputError(label, "(file)", "", "empty: no header row");
  if (curve.points.empty()) throw InputError(label, "(file)", "", "no data rows");
  return curve;
}

MeasuredCurve read_curve_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "(file)", "", "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_curve_csv(ss.str(), path);
}

}  // namespace vekta::instrument
