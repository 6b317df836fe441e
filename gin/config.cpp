#include "gin/config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <type_traits>
#include <utility>

#include "gin/error.h"
#include "gin/options/compositions.h"

namespace gin {
namespace config {

std::string format_number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  // Shortest text that reads back to the same double.
  char buf[64];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s(buf);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string Rule::describe() const {
  if (!choices.empty()) {
    std::string s = "one of: ";
    for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
    return s;
  }
  std::string lo = format_number(min), hi = format_number(max);
  return std::string(min_open ? "(" : "[") + lo + ", " + hi + (max_open ? ")" : "]");
}

}  // namespace config

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

namespace {

using config::format_number;
using config::Rule;

/// Collects every dotted key (for suggestions and config_keys()).
struct KeyCollector {
  std::string prefix;
  std::vector<std::string>* keys;
  template <class T>
  void operator()(const char* key, T&, const char*, const Rule& = {}) {
    keys->push_back(prefix + key);
  }
  template <class S>
  void group(const char* key, S& section) {
    KeyCollector sub{prefix + key + ".", keys};
    section.visit(sub);
  }
};

std::vector<std::string> all_keys() {
  std::vector<std::string> keys;
  Config c;
  KeyCollector collector{"", &keys};
  c.visit(collector);
  return keys;
}

std::string last_component(const std::string& key) {
  const auto pos = key.rfind('.');
  return pos == std::string::npos ? key : key.substr(pos + 1);
}

/// "did you mean" for an unknown key: the closest sibling, else a key elsewhere with that name.
std::string suggestion(const std::string& full_key, const std::vector<std::string>& siblings) {
  const std::string name = last_component(full_key);
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& s : siblings) {
    const std::size_t d = edit_distance(name, last_component(s));
    if (d < best_d) {
      best_d = d;
      best = s;
    }
  }
  const std::size_t allowed = std::max<std::size_t>(2, name.size() / 3);
  if (!best.empty() && best_d <= allowed) return best;
  for (const auto& k : all_keys())
    if (last_component(k) == name) return k;
  return {};
}

/// Where a value came from: "file:line" or "--set key=value".
struct Location {
  std::string source;
  const std::map<std::string, std::string>* overrides;
  std::string at(const std::string& key, const YAML::Node& node) const {
    const auto it = overrides->find(key);
    if (it != overrides->end()) return "--set " + key + "=" + it->second;
    const YAML::Mark mark = node.Mark();
    if (mark.line >= 0) return source + ":" + std::to_string(mark.line + 1);
    return source;
  }
};

std::string scalar_text(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a list";
  return "nothing";
}

template <class T>
constexpr const char* type_name() {
  if constexpr (std::is_enum_v<T>)
    return "a name";
  else if constexpr (std::is_same_v<T, bool>)
    return "true or false";
  else if constexpr (std::is_integral_v<T> && std::is_unsigned_v<T>)
    return "a non-negative integer";
  else if constexpr (std::is_integral_v<T>)
    return "an integer";
  else if constexpr (std::is_floating_point_v<T>)
    return "a number";
  else
    return "a string";
}

/// Reads one section from a YAML mapping; unknown keys are reported after the section is read.
struct Reader {
  YAML::Node map;
  std::string prefix;
  const Location* where;
  std::vector<std::string> seen;

  [[noreturn]] void fail(const std::string& key, const YAML::Node& node, const std::string& msg) {
    throw ConfigError(where->at(key, node) + ": " + key + ": " + msg);
  }

  template <class T>
  T convert(const std::string& key, const YAML::Node& node) {
    if (!node.IsScalar())
      fail(key, node, std::string("expected ") + type_name<T>() + ", got " + scalar_text(node));
    const std::string& text = node.Scalar();
    if constexpr (std::is_same_v<T, std::string>) {
      return text;
    } else if constexpr (std::is_same_v<T, bool>) {
      if (text == "true" || text == "True" || text == "TRUE") return true;
      if (text == "false" || text == "False" || text == "FALSE") return false;
      fail(key, node, std::string("expected true or false, got '") + text + "'");
    } else {
      errno = 0;
      char* end = nullptr;
      if constexpr (std::is_integral_v<T>) {
        if constexpr (std::is_unsigned_v<T>) {
          if (!text.empty() && text[0] == '-')
            fail(key, node, std::string("expected ") + type_name<T>() + ", got '" + text + "'");
          const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
          if (text.empty() || *end != '\0' || errno == ERANGE)
            fail(key, node, std::string("expected ") + type_name<T>() + ", got '" + text + "'");
          return static_cast<T>(v);
        } else {
          const long long v = std::strtoll(text.c_str(), &end, 10);
          if (text.empty() || *end != '\0' || errno == ERANGE)
            fail(key, node, std::string("expected ") + type_name<T>() + ", got '" + text + "'");
          return static_cast<T>(v);
        }
      } else {
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(v))
          fail(key, node, std::string("expected a finite number, got '") + text + "'");
        return static_cast<T>(v);
      }
    }
  }

  template <class T>
  void operator()(const char* name, T& value, const char*, const Rule& rule = {}) {
    seen.push_back(name);
    const YAML::Node node = map[name];
    if (!node.IsDefined() || node.IsNull()) return;  // keep the default
    const std::string key = prefix + name;
    if constexpr (std::is_enum_v<T>) {
      const std::string text = convert<std::string>(key, node);
      if (!config::parse_name(text, value))
        fail(key, node, "'" + text + "' is not allowed: " + config::names_rule<T>().describe());
      return;
    } else {
      value = convert<T>(key, node);
    }
    if constexpr (std::is_same_v<T, std::string>) {
      if (!rule.choices.empty() &&
          std::find(rule.choices.begin(), rule.choices.end(), value) == rule.choices.end())
        fail(key, node, "'" + value + "' is not allowed: " + rule.describe());
    } else if constexpr (!std::is_same_v<T, bool> && !std::is_enum_v<T>) {
      if (rule.has_interval() && !rule.allows(static_cast<double>(value)))
        fail(key, node, node.Scalar() + " is out of range: allowed " + rule.describe());
    }
  }

  template <class S>
  void group(const char* name, S& section) {
    seen.push_back(name);
    const std::string key = prefix + name;
    YAML::Node node = map[name];
    if (node.IsDefined() && !node.IsNull()) {
      if (!node.IsMap()) fail(key, node, "expected a mapping of keys, got " + scalar_text(node));
      Reader sub{node, key + ".", where, {}};
      section.visit(sub);
      sub.check_unknown();
    }
    for (const auto& problem : section.cross_check()) {
      const std::string k = key + "." + problem.key;
      YAML::Node at = node.IsMap() ? node[problem.key] : node;
      throw ConfigError(where->at(k, at.IsDefined() ? at : node) + ": " + k + ": " +
                        problem.message);
    }
  }

  void check_unknown() {
    for (auto it = map.begin(); it != map.end(); ++it) {
      const std::string name = it->first.Scalar();
      if (std::find(seen.begin(), seen.end(), name) != seen.end()) continue;
      const std::string key = prefix + name;
      std::vector<std::string> siblings;
      for (const auto& s : seen) siblings.push_back(prefix + s);
      const std::string hint = suggestion(key, siblings);
      const std::string loc = where->at(key, it->first);
      std::string msg = loc + ": unknown key '" + key + "'";
      if (!hint.empty())
        msg += " (did you mean '" + hint + "'?)";
      else {
        msg += "; allowed here: ";
        for (std::size_t i = 0; i < seen.size(); ++i) msg += (i ? ", " : "") + seen[i];
      }
      throw ConfigError(msg);
    }
  }
};

/// Writes the configuration as commented YAML.
struct Writer {
  std::ostringstream* out;
  int indent = 0;

  static std::string quote(const std::string& s) {
    std::string q = "\"";
    for (const char c : s) {
      if (c == '"' || c == '\\') q += '\\';
      q += c;
    }
    return q + "\"";
  }
  template <class T>
  void operator()(const char* name, T& value, const char* doc, const Rule& = {}) {
    std::string text;
    if constexpr (std::is_enum_v<T>)
      text = quote(config::name_of(value));
    else if constexpr (std::is_same_v<T, std::string>)
      text = quote(value);
    else if constexpr (std::is_same_v<T, bool>)
      text = value ? "true" : "false";
    else if constexpr (std::is_integral_v<T>)
      text = std::to_string(value);
    else
      text = format_number(value);
    *out << std::string(indent, ' ') << name << ": " << text;
    if (doc && *doc) *out << "  # " << doc;
    *out << "\n";
  }
  template <class S>
  void group(const char* name, S& section) {
    *out << std::string(indent, ' ') << name << ":\n";
    Writer sub{out, indent + 2};
    section.visit(sub);
  }
};

/// Splits "a.b.c=value" and puts value into the YAML tree at a/b/c.
void apply_override(YAML::Node& root, const std::string& text,
                    std::map<std::string, std::string>& overrides) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set " + text + ": expected section.key=value");
  const std::string key = text.substr(0, eq);
  const std::string value = text.substr(eq + 1);
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  const auto keys = all_keys();
  if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
    std::string best;
    std::size_t best_d = std::string::npos;
    for (const auto& k : keys) {
      const std::size_t d = edit_distance(key, k);
      if (d < best_d) {
        best_d = d;
        best = k;
      }
    }
    std::string msg = "--set " + text + ": unknown key '" + key + "'";
    if (best_d <= std::max<std::size_t>(2, key.size() / 3))
      msg += " (did you mean '" + best + "'?)";
    throw ConfigError(msg);
  }
  YAML::Node node;
  try {
    node = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + text + ": value is not valid YAML: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (next.IsDefined() && !next.IsNull() && !next.IsMap())
      throw ConfigError("--set " + text + ": '" + parts[i] + "' is not a section in the file");
    if (!next.IsDefined() || next.IsNull()) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[parts[i]];
    }
    chain.push_back(next);
  }
  chain.back()[parts.back()] = node;
  overrides[key] = value;
}

/// The node at a dotted key ("model.encoder"), or an empty node when the file does not set it.
YAML::Node node_at(const YAML::Node& map, const std::vector<std::string>& parts,
                   std::size_t i = 0) {
  if (i == parts.size()) return map;
  if (!map.IsMap()) return YAML::Node();
  const YAML::Node next = map[parts[i]];
  if (!next.IsDefined()) return YAML::Node();
  return node_at(next, parts, i + 1);
}

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  return parts;
}

/// A broken rule between sections: the keys involved, each with the message reported when it is
/// the one blamed (the first of them the file or a --set names); a message follows "<where>: <key>: ".
struct CrossProblem {
  std::vector<std::pair<std::string, std::string>> keys;
};

/// The rules that join sections, checked when the configuration is read so that `gin config`
/// rejects what `gin train` would (make_agent relies on them).
std::vector<CrossProblem> across_sections(const Config& c) {
  const CompositionProblem p = composition_problem(c.algo.name, c.model.encoder);
  if (p.encoder_message.empty()) return {};
  return {{{{"model.encoder", p.encoder_message}, {"algo.name", p.algo_message}}}};
}

void check_across_sections(const Config& config, const YAML::Node& root, const Location& where) {
  for (const auto& problem : across_sections(config)) {
    auto blamed = problem.keys.front();
    YAML::Node node;
    for (const auto& entry : problem.keys) {
      const YAML::Node at = node_at(root, split_key(entry.first));
      if (at.IsDefined() && !at.IsNull()) {
        blamed = entry;
        node = at;
        break;
      }
    }
    throw ConfigError(where.at(blamed.first, node) + ": " + blamed.first + ": " + blamed.second);
  }
}

}  // namespace

Config parse_config(const std::string& yaml_text, const std::string& source,
                    const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ":" + std::to_string(e.mark.line + 1) +
                      ": malformed YAML: " + e.msg);
  }
  if (root.IsDefined() && !root.IsNull() && !root.IsMap()) {
    std::string sections;
    for (const auto& k : all_keys()) {
      const std::string top = k.substr(0, k.find('.'));
      if (sections.find(top + ",") == std::string::npos) sections += top + ", ";
    }
    sections.resize(sections.size() - 2);
    throw ConfigError(source + ":1: expected a mapping of sections (" + sections + "), got " +
                      scalar_text(root));
  }
  std::map<std::string, std::string> override_values;
  for (const auto& o : overrides) apply_override(root, o, override_values);
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);

  Config config;
  const Location where{source, &override_values};
  Reader reader{root, "", &where, {}};
  config.visit(reader);
  reader.check_unknown();
  check_across_sections(config, root, where);
  return config;
}

Config load_config(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open configuration file (missing or unreadable)");
  std::stringstream text;
  text << in.rdbuf();
  return parse_config(text.str(), path, overrides);
}

std::string to_yaml(const Config& config) {
  std::ostringstream out;
  out << "# gin-cpp resolved configuration\n";
  Writer writer{&out, 0};
  Config copy = config;
  copy.visit(writer);
  return out.str();
}

std::vector<std::string> config_keys() { return all_keys(); }

}  // namespace gin
