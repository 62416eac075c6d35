#pragma once
// Names written once: one constexpr table per enum holds the names its values have in scene,
// protocol and run files and on the command line, and serves both directions (name_of,
// value_of). A name that is not in the table is an InputError naming the file, the key, the
// value and the allowed names.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "core/errors.hpp"

namespace vekta::names {

template <class E, std::size_t N>
struct NameTable {
  std::array<std::pair<E, std::string_view>, N> entries;
};

namespace detail {
template <class E, std::size_t N, std::size_t... I>
constexpr NameTable<E, N> make_table(const std::pair<E, std::string_view> (&e)[N],
                                     std::index_sequence<I...>) {
  return NameTable<E, N>{{{e[I]...}}};
}
}  // namespace detail

/// `constexpr auto kNames = names::table<Kind>({{Kind::a, "a"}, {Kind::b, "b"}});`
template <class E, std::size_t N>
constexpr NameTable<E, N> table(const std::pair<E, std::string_view> (&entries)[N]) {
  return detail::make_table(entries, std::make_index_sequence<N>{});
}

/// The name of `value`; empty if the table lacks it (the round-trip tests rule that out).
template <class E, std::size_t N>
constexpr std::string_view name_of(const NameTable<E, N>& t, E value) {
  for (const auto& entry : t.entries)
    if (entry.first == value) return entry.second;
  return {};
}

/// The value named `name`, if any.
template <class E, std::size_t N>
constexpr std::optional<E> find(const NameTable<E, N>& t, std::string_view name) {
  for (const auto& entry : t.entries)
    if (entry.second == name) return entry.first;
  return std::nullopt;
}

/// The allowed names for messages, quoted as in TOML: `"a", "b" or "c"`.
template <class E, std::size_t N>
std::string allowed(const NameTable<E, N>& t) {
  std::string out;
  for (std::size_t k = 0; k < N; ++k) {
    if (k > 0) out += k + 1 == N ? " or " : ", ";
    out += '"';
    out += t.entries[k].second;
    out += '"';
  }
  return out;
}

/// The value named `name`; an InputError (file, key, the name, the allowed names) if there is
/// none. (io::TableReader::choice does the same with the value's TOML text, quotes included.)
template <class E, std::size_t N>
E value_of(const NameTable<E, N>& t, std::string_view name, const std::string& file,
           const std::string& key) {
  if (const std::optional<E> v = find(t, name)) return *v;
  throw InputError(file, key, std::string(name), "expected " + allowed(t));
}

}  // namespace vekta::names
