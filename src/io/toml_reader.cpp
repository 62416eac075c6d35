#include "io/toml_reader.hpp"

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

namespace vekta::io {

std::string toml_value_text(const toml::node& node) {
  std::ostringstream os;
  node.visit([&os](const auto& v) { os << v; });
  return os.str();
}

TableReader::TableReader(std::string file, std::string table_name, const toml::table* table)
    : file_(std::move(file)), name_(std::move(table_name)), table_(table) {}

std::string TableReader::qualified(const std::string& key) const {
  return name_.empty() ? key : "[" + name_ + "] " + key;
}

void TableReader::fail(const std::string& key, const std::string& value,
                       const std::string& problem) const {
  throw InputError(file_, qualified(key), value, problem);
}

bool TableReader::has(const std::string& key) const {
  return table_ && table_->contains(key);
}

std::string TableReader::value_text(const std::string& key) const {
  const toml::node* node = table_ ? table_->get(key) : nullptr;
  return node ? toml_value_text(*node) : "";
}

std::vector<const toml::table*> TableReader::tables(const std::string& key) {
  std::vector<const toml::table*> out;
  const toml::node* node = find(key);
  if (!node) return out;
  const auto* arr = node->as_array();
  if (!arr)
    fail(key, toml_value_text(*node), "expected an array of tables ([[" + key + "]] blocks)");
  for (const toml::node& e : *arr) {
    if (!e.as_table()) fail(key, toml_value_text(e), "expected a table in the array");
    out.push_back(e.as_table());
  }
  return out;
}

const toml::node* TableReader::find(const std::string& key) {
  read_.insert(key);
  if (!table_) return nullptr;
  return table_->get(key);
}

double TableReader::number(const std::string& key, double fallback, double lo, double hi) {
  const toml::node* node = find(key);
  if (!node) return fallback;
  double v;
  if (const auto* d = node->as_floating_point()) {
    v = d->get();
  } else if (const auto* i = node->as_integer()) {
    v = static_cast<double>(i->get());
  } else {
    fail(key, toml_value_text(*node), "expected a number");
  }
  if (!std::isfinite(v) || v < lo || v > hi) {
    std::ostringstream os;
    os << "out of range [" << lo << ", " << hi << "]";
    fail(key, toml_value_text(*node), os.str());
  }
  return v;
}

double TableReader::positive(const std::string& key, double fallback, double hi) {
  const double v = number(key, fallback, 0.0, hi);
  if (v <= 0.0) fail(key, toml_value_text(*table_->get(key)), "must be > 0");
  return v;
}

int TableReader::integer(const std::string& key, int fallback, int lo, int hi) {
  const toml::node* node = find(key);
  if (!node) return fallback;
  const auto* i = node->as_integer();
  if (!i) fail(key, toml_value_text(*node), "expected an integer");
  if (i->get() < lo || i->get() > hi)
    fail(key, toml_value_text(*node),
         "out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(i->get());
}

bool TableReader::boolean(const std::string& key, bool fallback) {
  const toml::node* node = find(key);
  if (!node) return fallback;
  const auto* b = node->as_boolean();
  if (!b) fail(key, toml_value_text(*node), "expected true or false");
  return b->get();
}

std::string TableReader::string(const std::string& key, const std::string& fallback) {
  const toml::node* node = find(key);
  if (!node) return fallback;
  const auto* s = node->as_string();
  if (!s) fail(key, toml_value_text(*node), "expected a string");
  return s->get();
}

std::vector<double> TableReader::numbers(const std::string& key,
                                         const std::vector<double>& fallback, double lo,
                                         double hi) {
  const toml::node* node = find(key);
  if (!node) return fallback;
  const auto* arr = node->as_array();
  if (!arr) fail(key, toml_value_text(*node), "expected an array of numbers");
  std::vector<double> out;
  for (const toml::node& el : *arr) {
    double v;
    if (const auto* d = el.as_floating_point()) {
      v = d->get();
    } else if (const auto* i = el.as_integer()) {
      v = static_cast<double>(i->get());
    } else {
      fail(key, toml_value_text(*node), "expected an array of numbers");
    }
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream os;
      os << "element " << v << " out of range [" << lo << ", " << hi << "]";
      fail(key, toml_value_text(*node), os.str());
    }
    out.push_back(v);
  }
  return out;
}

std::vector<double> TableReader::flat_pairs(const std::string& key, double lo, double hi) {
  const toml::node* node = find(key);
  if (!node) return {};
  const auto* arr = node->as_array();
  if (!arr || arr->empty()) fail(key, toml_value_text(*node), "expected an array of [a, b] pairs");
  std::vector<double> out;
  for (const toml::node& el : *arr) {
    const auto* pair = el.as_array();
    if (!pair || pair->size() != 2) fail(key, toml_value_text(el), "expected a pair [a, b]");
    for (const toml::node& v : *pair) {
      const std::optional<double> d = v.value<double>();
      if (!d || !std::isfinite(*d) || *d < lo || *d > hi)
        fail(key, toml_value_text(el), "expected numbers in range");
      out.push_back(*d);
    }
  }
  return out;
}

const toml::table* TableReader::subtable(const std::string& key) {
  const toml::node* node = find(key);
  if (!node) return nullptr;
  const auto* t = node->as_table();
  if (!t) fail(key, toml_value_text(*node), "expected a table");
  return t;
}

void TableReader::finish() const {
  if (!table_) return;
  for (const auto& [k, v] : *table_) {
    const std::string key(k.str());
    if (!read_.count(key)) fail(key, toml_value_text(v), "unknown key");
  }
}

toml::table parse_toml_file(const std::string& path, std::string* text_out) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "(file)", "", "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text_out) *text_out = text;
  return parse_toml_text(text, path);
}

toml::table parse_toml_text(const std::string& text, const std::string& label) {
  try {
    return toml::parse(text, label);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "line " << e.source().begin.line << ", column " << e.source().begin.column;
    throw InputError(label, os.str(), "",
                     std::string("TOML syntax error: ") + std::string(e.description()));
  }
}

}  // namespace vekta::io
