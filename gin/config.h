#pragma once
/// The experiment configuration: one YAML file, sections seed, env, features, model, algo,
/// train, eval, log. Strict: unknown keys, wrong types and out-of-range values are ConfigErrors
/// naming the file, line, key, value and what is allowed.
#include <cstdint>
#include <string>
#include <vector>

#include "gin/options/algo.h"
#include "gin/options/env.h"
#include "gin/options/features.h"
#include "gin/options/model.h"
#include "gin/options/pretrain.h"
#include "gin/options/run.h"

namespace gin {

struct Config {
  std::uint64_t seed = 1;  ///< root seed; every component's seed derives from it (gin/seed.h)
  EnvOptions env;
  FeatureOptions features;
  ModelOptions model;
  AlgoOptions algo;
  TrainOptions train;
  EvalOptions eval;
  LogOptions log;
  PretrainOptions pretrain;  ///< offline predictor training (gin pretrain)

  template <class V>
  void visit(V& v) {
    v("seed", seed, "root seed");
    v.group("env", env);
    v.group("features", features);
    v.group("model", model);
    v.group("algo", algo);
    v.group("train", train);
    v.group("eval", eval);
    v.group("log", log);
    v.group("pretrain", pretrain);
  }

  /// The label runs are grouped by in tables and plots (log.method, else algo.name).
  std::string method_label() const {
    return log.method.empty() ? config::name_of(algo.name) : log.method;
  }
};

/// Reads a YAML file, applies `--set` overrides ("section.key=value"), validates.
/// Throws ConfigError naming the path when the file is missing or unreadable.
Config load_config(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same from text; `source` names it in messages (a path, or "<string>").
Config parse_config(const std::string& yaml_text, const std::string& source,
                    const std::vector<std::string>& overrides = {});

/// The resolved configuration as YAML (every key, with its comment); parse_config of it gives
/// back the same structs.
std::string to_yaml(const Config& config);

/// Every dotted key the configuration knows, in file order ("env.dt", "env.reward.success").
std::vector<std::string> config_keys();

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace gin
