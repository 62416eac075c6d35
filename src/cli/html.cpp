#include "cli/html.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "core/errors.hpp"
#include "io/xml_text.hpp"

namespace vekta::cli::html {
namespace {

/// RFC 4648 base64 of `bytes`.
std::string base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    unsigned v = 0;
    for (size_t k = 0; k < 3; ++k)
      v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63u] : '=';
  }
  return out;
}

}  // namespace

std::string escape(const std::string& text) {
  return io::xml_escaped(text);
}

std::string number(double v) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// Built by appending: GCC 12 reports a false -Wrestrict on `"[" + std::string + ...` chains
// (GCC bug 105329).
std::string interval(double lo, double hi) {
  std::string out = "[";
  out.append(number(lo)).append(", ").append(number(hi)).append("]");
  return out;
}

std::string element(const std::string& tag, const std::string& content,
                    const std::string& attributes) {
  std::string out = "<";
  out.append(tag);
  if (!attributes.empty()) out.append(" ").append(attributes);
  out.append(">").append(content).append("</").append(tag).append(">");
  return out;
}

std::string table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows, const std::string& css_class) {
  std::string head, body;
  for (const std::string& h : header) head += element("th", escape(h));
  for (const auto& row : rows) {
    std::string cells;
    for (const std::string& c : row) cells += element("td", c);
    body += element("tr", cells) + "\n";
  }
  std::string inner = "\n";
  if (!header.empty()) inner.append(element("thead", element("tr", head))).append("\n");
  inner.append(element("tbody", "\n" + body)).append("\n");
  std::string attributes;
  if (!css_class.empty()) attributes.append("class=\"").append(css_class).append("\"");
  return element("table", inner, attributes) + "\n";
}

std::string png_image(const std::string& path, const std::string& alt, int width_px) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "file", "", "cannot read the picture to embed");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return "<img src=\"data:image/png;base64," + base64(bytes) + "\" alt=\"" + escape(alt) +
         "\" width=\"" + std::to_string(width_px) + "\"/>";
}

}  // namespace vekta::cli::html
