#pragma once
// Pieces of a self-contained, well-formed (XHTML-compatible) HTML page: escaping, numbers,
// tables and PNG images embedded as data URIs, so that nothing is fetched at view time.
#include <string>
#include <vector>

namespace vekta::cli::html {

/// Text with &, <, > and " escaped.
std::string escape(const std::string& text);
/// A number as the report prints it: 4 significant digits (printf %.4g); ∞, −∞ or "n/a".
std::string number(double v);
/// "[lo, hi]" with number() ends.
std::string interval(double lo, double hi);
/// <tag attributes>content</tag>; `content` is HTML already.
std::string element(const std::string& tag, const std::string& content,
                    const std::string& attributes = "");
/// A table: a header row of escaped text (none if `header` is empty), then rows of cells that
/// are HTML already.
std::string table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows,
                  const std::string& css_class = "");
/// <img> of a PNG file, embedded as a base64 data URI; throws InputError when it cannot be read.
std::string png_image(const std::string& path, const std::string& alt, int width_px);

}  // namespace vekta::cli::html
