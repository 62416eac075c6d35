#pragma once
// Text inside XML (the XDMF files) and XHTML (the reports): the five special characters escaped.
#include <string>

namespace vekta::io {

/// `text` with &, <, >, " escaped as entities (' is left alone: attributes use double quotes).
inline std::string xml_escaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace vekta::io
