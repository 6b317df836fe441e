#pragma once
/// Rules that a configuration value must satisfy, used by the options structs' visit().
#include <array>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gin::config {

/// What values a key allows: a numeric interval (open or closed ends) and/or a list of choices.
struct Rule {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
  std::vector<std::string> choices;  ///< non-empty: the value must be one of these strings

  bool has_interval() const {
    return min != -std::numeric_limits<double>::infinity() ||
           max != std::numeric_limits<double>::infinity();
  }
  bool allows(double v) const {
    if (min_open ? !(v > min) : !(v >= min)) return false;
    if (max_open ? !(v < max) : !(v <= max)) return false;
    return true;
  }
  /// Human-readable form: "(0, inf)", "[1, 100]", "one of: column, symmetric".
  std::string describe() const;
};

inline Rule any() { return {}; }
/// (0, inf)
inline Rule positive() {
  Rule r;
  r.min = 0.0;
  r.min_open = true;
  return r;
}
/// [0, inf)
inline Rule non_negative() {
  Rule r;
  r.min = 0.0;
  return r;
}
/// [lo, inf)
inline Rule at_least(double lo) {
  Rule r;
  r.min = lo;
  return r;
}
/// [lo, hi]
inline Rule closed(double lo, double hi) {
  Rule r;
  r.min = lo;
  r.max = hi;
  return r;
}
/// (lo, hi)
inline Rule open(double lo, double hi) {
  Rule r;
  r.min = lo;
  r.max = hi;
  r.min_open = r.max_open = true;
  return r;
}
/// (lo, hi]
inline Rule left_open(double lo, double hi) {
  Rule r = closed(lo, hi);
  r.min_open = true;
  return r;
}
/// One of the given strings.
inline Rule one_of(std::vector<std::string> choices) {
  Rule r;
  r.choices = std::move(choices);
  return r;
}

/// A key whose value is one of a fixed set of names, read once into the enum E. Specialise for E:
///   template <> struct Names<E> { static constexpr std::array<std::pair<E, const char*>, 2>
///   entries{{{E::a, "a"}, {E::b, "b"}}}; };
/// The config reader then accepts exactly those names (an error lists them), the writer and
/// name_of give them back, and the code compares enum values instead of strings.
template <class E>
struct Names;

/// The configuration name of an enum value ("?" for a value outside the table).
template <class E>
const char* name_of(E value) {
  for (const auto& entry : Names<E>::entries)
    if (entry.first == value) return entry.second;
  return "?";
}

/// The enum value named `text`; false (value untouched) when no entry has that name.
template <class E>
bool parse_name(const std::string& text, E& value) {
  for (const auto& entry : Names<E>::entries)
    if (text == entry.second) {
      value = entry.first;
      return true;
    }
  return false;
}

/// The rule an enum key obeys: one of its names, in table order.
template <class E>
Rule names_rule() {
  std::vector<std::string> names;
  for (const auto& entry : Names<E>::entries) names.emplace_back(entry.second);
  return one_of(std::move(names));
}

/// The enum value named `text`, for code that holds a name (tests, tools); throws
/// std::invalid_argument naming the allowed names otherwise. Configuration files go through the
/// reader, whose errors also name the file, line and key.
template <class E>
E named(const std::string& text) {
  E value{};
  if (!parse_name(text, value))
    throw std::invalid_argument("'" + text + "' is not allowed: " + names_rule<E>().describe());
  return value;
}

/// A cross-field problem found after reading: the key it is reported against and why.
struct Problem {
  std::string key;      ///< dotted key relative to the section, e.g. "route_length_max"
  std::string message;  ///< what is wrong and what is allowed
};

}  // namespace gin::config
