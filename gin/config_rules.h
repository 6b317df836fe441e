#pragma once
/// Rules that a configuration value must satisfy, used by the options structs' visit().
#include <limits>
#include <string>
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

/// A cross-field problem found after reading: the key it is reported against and why.
struct Problem {
  std::string key;      ///< dotted key relative to the section, e.g. "route_length_max"
  std::string message;  ///< what is wrong and what is allowed
};

}  // namespace gin::config
