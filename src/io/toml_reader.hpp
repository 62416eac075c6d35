#pragma once
// Schema-checked reading of one TOML table: every key read is recorded, and finish() rejects
// any key that was not, so a misspelt key is an error rather than silently ignored.
#include <toml++/toml.h>
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/names.hpp"

namespace vekta::io {

/// TOML text of a node, for error messages ("abc", 1.5, [1, 2]).
std::string toml_value_text(const toml::node& node);

class TableReader {
 public:
  /// `table` may be null (table absent): every key then takes its default.
  TableReader(std::string file, std::string table_name, const toml::table* table);

  double number(const std::string& key, double fallback, double lo, double hi);
  /// A number that must be > lo (an open lower bound, e.g. a viscosity ratio > 0).
  double positive(const std::string& key, double fallback, double hi = 1e300);
  int integer(const std::string& key, int fallback, int lo, int hi);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  /// A string that must be one of the names of `table` (core/names.hpp).
  template <class E, std::size_t N>
  E choice(const std::string& key, E fallback, const names::NameTable<E, N>& table);
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback,
                              double lo, double hi);
  /// An array of [a, b] number pairs, flattened: [[0, 1.5], [10, 1.75]] -> {0, 1.5, 10, 1.75}.
  std::vector<double> flat_pairs(const std::string& key, double lo, double hi);
  /// Sub-table `key`, or null if absent; an error if present but not a table.
  const toml::table* subtable(const std::string& key);
  bool has(const std::string& key) const;
  /// The TOML text of `key`'s value (for messages), or "" if absent.
  std::string value_text(const std::string& key) const;
  /// An array of tables ([[key]] blocks); empty if absent; an error if any entry is not a table.
  std::vector<const toml::table*> tables(const std::string& key);

  /// Throws InputError for the first key that no getter asked for.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& value,
                         const std::string& problem) const;
  std::string qualified(const std::string& key) const;

 private:
  const toml::node* find(const std::string& key);
  std::string file_, name_;
  const toml::table* table_;
  std::set<std::string> read_;
};

template <class E, std::size_t N>
E TableReader::choice(const std::string& key, E fallback, const names::NameTable<E, N>& table) {
  const toml::node* node = find(key);
  if (!node) return fallback;
  const auto* s = node->as_string();
  if (!s) fail(key, toml_value_text(*node), "expected a string");
  if (const std::optional<E> v = names::find(table, s->get())) return *v;
  fail(key, toml_value_text(*node), "expected " + names::allowed(table));
}

/// Parse a TOML document from `path`; a syntax error is an InputError naming line and column.
toml::table parse_toml_file(const std::string& path, std::string* text_out);
/// Parse TOML text; `label` stands for the file name in error messages.
toml::table parse_toml_text(const std::string& text, const std::string& label);

}  // namespace vekta::io
