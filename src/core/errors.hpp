#pragma once
// The two failure classes a user sees, with the process exit code each maps to (docs/usage.md,
// "Exit codes").
#include <stdexcept>
#include <string>

namespace vekta {

/// Bad input: a scene, protocol or CSV. Exit code 2. The message names file, key and value.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& key, const std::string& value,
             const std::string& problem)
      : std::runtime_error(file + ": " + key + (value.empty() ? "" : " = " + value) + ": " +
                           problem),
        file_(file),
        key_(key),
        value_(value) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }

 private:
  std::string file_, key_, value_;
};

/// A numerical failure during a run (NaN, drift, collapsed element, GMRES). Exit code 3.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(double t, const std::string& quantity, const std::string& detail,
                 const std::string& suggestion)
      : std::runtime_error("numerical failure at t = " + std::to_string(t) + ": " + quantity +
                           ": " + detail + (suggestion.empty() ? "" : " (" + suggestion + ")")),
        t_(t),
        quantity_(quantity) {}
  double time() const { return t_; }
  const std::string& quantity() const { return quantity_; }

 private:
  double t_;
  std::string quantity_;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitNumerical = 3;
inline constexpr int kExitInterrupted = 130;

}  // namespace vekta
