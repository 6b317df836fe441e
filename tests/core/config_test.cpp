#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

#include "gin/config.h"
#include "gin/error.h"

namespace {

/// Parses `text` and returns the ConfigError message (fails the test when none is thrown).
std::string config_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    gin::parse_config(text, "exp.yaml", overrides);
  } catch (const gin::ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError for:\n" << text;
  return {};
}

TEST(Config, DefaultsWhenEmpty) {
  const gin::Config c = gin::parse_config("", "<string>");
  EXPECT_EQ(c.seed, 1u);
  EXPECT_DOUBLE_EQ(c.env.dt, 0.1);
  EXPECT_EQ(c.features.nodes, 10);
  EXPECT_EQ(c.algo.name, gin::AlgoKind::gin);
  EXPECT_EQ(c.model.encoder, gin::EncoderKind::social);
  EXPECT_EQ(c.model.head, gin::HeadKind::dap);
  EXPECT_EQ(c.method_label(), "gin");
}

TEST(Config, ReadsValuesOfEveryType) {
  const gin::Config c = gin::parse_config(R"(
seed: 7
env:
  dt: 0.05
  net_file: maps/x.net.xml
  npc_count: 12
  reward:
    success: 20
features:
  wedge: false
  normalization: symmetric
model:
  encoder: vgru
  head: "maxpool"
log:
  method: GIN-B3
)",
                                          "exp.yaml");
  EXPECT_EQ(c.seed, 7u);
  EXPECT_DOUBLE_EQ(c.env.dt, 0.05);
  EXPECT_EQ(c.env.net_file, "maps/x.net.xml");
  EXPECT_EQ(c.env.npc_count, 12);
  EXPECT_DOUBLE_EQ(c.env.reward.success, 20.0);
  EXPECT_FALSE(c.features.wedge);
  EXPECT_EQ(c.features.normalization, gin::NormalizationKind::symmetric);
  EXPECT_EQ(c.model.encoder, gin::EncoderKind::vgru);
  EXPECT_EQ(c.model.head, gin::HeadKind::maxpool);
  EXPECT_EQ(c.method_label(), "GIN-B3");
}

/// Every name of an enum key's table reads back to its own value, and its value writes that name;
/// `file(name)` is a configuration that sets the key to that name.
template <class E>
void expect_names_round_trip(const std::string& key,
                             const std::function<std::string(const std::string&)>& file) {
  for (const auto& [value, name] : gin::config::Names<E>::entries) {
    EXPECT_STREQ(gin::config::name_of(value), name);
    EXPECT_EQ(gin::config::named<E>(name), value) << name;
    const gin::Config c = gin::parse_config(file(name), "exp.yaml");
    EXPECT_NE(gin::to_yaml(c).find(key + ": \"" + name + "\""), std::string::npos) << name;
  }
}

TEST(ConfigEnums, EveryNameReadsBackToItsValue) {
  // model.encoder none is for the single-frame algorithms, the others for gin.
  expect_names_round_trip<gin::EncoderKind>("encoder", [](const std::string& name) {
    return "model:\n  encoder: " + name + "\nalgo:\n  name: " + (name == "none" ? "sac" : "gin");
  });
  expect_names_round_trip<gin::HeadKind>(
      "head", [](const std::string& name) { return "model:\n  head: " + name + "\n"; });
  expect_names_round_trip<gin::AlgoKind>("name", [](const std::string& name) {
    return "model:\n  encoder: " + std::string(name == "gin" ? "social" : "none") +
           "\nalgo:\n  name: " + name + "\n";
  });
}

TEST(ConfigEnums, ANameOutsideTheTableIsRefusedWithTheAllowedNames) {
  EXPECT_THROW(gin::config::named<gin::HeadKind>("max"), std::invalid_argument);
  try {
    gin::config::named<gin::AlgoKind>("ppo");
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "'ppo' is not allowed: one of: sac, wcsac, gin");
  }
  gin::AlgoKind kept = gin::AlgoKind::wcsac;
  EXPECT_FALSE(gin::config::parse_name("GIN", kept));  // names are case-sensitive
  EXPECT_EQ(kept, gin::AlgoKind::wcsac);
  EXPECT_EQ(config_error("algo:\n  name: ppo\n"),
            "exp.yaml:2: algo.name: 'ppo' is not allowed: one of: sac, wcsac, gin");
  EXPECT_EQ(config_error("model:\n  head: [dap]\n"),
            "exp.yaml:2: model.head: expected a string, got a list");
}

// ---- at least ten distinct bad-config cases, each with the exact key and line ----

TEST(ConfigErrors, UnknownKeyWithSuggestion) {
  EXPECT_EQ(config_error("env:\n  dt: 0.1\n  dtt: 0.2\n"),
            "exp.yaml:3: unknown key 'env.dtt' (did you mean 'env.dt'?)");
}

TEST(ConfigErrors, UnknownSectionWithSuggestion) {
  EXPECT_EQ(config_error("seed: 3\nfeature:\n  nodes: 4\n"),
            "exp.yaml:2: unknown key 'feature' (did you mean 'features'?)");
}

TEST(ConfigErrors, KeyInTheWrongSectionPointsToTheRightOne) {
  EXPECT_EQ(config_error("algo:\n  gamma: 0.9\n  sensor_range: 30\n"),
            "exp.yaml:3: unknown key 'algo.sensor_range' (did you mean 'env.sensor_range'?)");
}

TEST(ConfigErrors, UnknownNestedKey) {
  EXPECT_EQ(config_error("env:\n  reward:\n    succes: 3\n"),
            "exp.yaml:3: unknown key 'env.reward.succes' (did you mean 'env.reward.success'?)");
}

TEST(ConfigErrors, WrongTypeNumber) {
  EXPECT_EQ(config_error("env:\n  dt: fast\n"),
            "exp.yaml:2: env.dt: expected a finite number, got 'fast'");
}

TEST(ConfigErrors, WrongTypeInteger) {
  EXPECT_EQ(config_error("\nalgo:\n  batch_size: 12.5\n"),
            "exp.yaml:3: algo.batch_size: expected an integer, got '12.5'");
}

TEST(ConfigErrors, WrongTypeBool) {
  EXPECT_EQ(config_error("features:\n  wedge: maybe\n"),
            "exp.yaml:2: features.wedge: expected true or false, got 'maybe'");
}

TEST(ConfigErrors, MappingWhereScalarExpected) {
  EXPECT_EQ(config_error("env:\n  dt:\n    a: 1\n"),
            "exp.yaml:3: env.dt: expected a number, got a mapping");
}

TEST(ConfigErrors, NegativeBatch) {
  EXPECT_EQ(config_error("algo:\n  batch_size: -4\n"),
            "exp.yaml:2: algo.batch_size: -4 is out of range: allowed [1.0, 100000.0]");
}

TEST(ConfigErrors, TooFewNodes) {
  EXPECT_EQ(config_error("features:\n  nodes: 1\n"),
            "exp.yaml:2: features.nodes: 1 is out of range: allowed [2.0, 64.0]");
}

TEST(ConfigErrors, HistoryBelowOne) {
  EXPECT_EQ(config_error("features:\n  history: 0\n"),
            "exp.yaml:2: features.history: 0 is out of range: allowed [1.0, 200.0]");
}

TEST(ConfigErrors, NonPositiveDt) {
  EXPECT_EQ(config_error("env:\n  max_steer: 0.3\n  dt: 0\n"),
            "exp.yaml:3: env.dt: 0 is out of range: allowed (0.0, 1.0]");
}

TEST(ConfigErrors, AlphaOutsideOpenInterval) {
  EXPECT_EQ(config_error("algo:\n  cvar_alpha: 1\n"),
            "exp.yaml:2: algo.cvar_alpha: 1 is out of range: allowed (0.0, 1.0)");
}

TEST(ConfigErrors, ChoiceNotAllowed) {
  EXPECT_EQ(config_error("model:\n  encoder: transformer\n"),
            "exp.yaml:2: model.encoder: 'transformer' is not allowed: one of: social, vgru, "
            "random_noise, hmm, none");
}

TEST(ConfigErrors, NegativeSeed) {
  EXPECT_EQ(config_error("seed: -1\n"),
            "exp.yaml:1: seed: expected a non-negative integer, got '-1'");
}

TEST(ConfigErrors, CrossFieldRouteLengths) {
  EXPECT_EQ(config_error("env:\n  route_length_min: 300\n  route_length_max: 200\n"),
            "exp.yaml:2: env.route_length_min: must not exceed env.route_length_max (200.000000)");
}

TEST(ConfigErrors, UpdateAfterMustFitInTheReplay) {
  EXPECT_EQ(config_error("train:\n  replay_size: 2000\n  update_after: 2000\n"),
            "exp.yaml:3: train.update_after: must be below train.replay_size (2000): the replay "
            "never holds that many transitions");
}

TEST(ConfigErrors, DemonstrationsNeedTheRuleDriversWarmUp) {
  EXPECT_EQ(config_error("train:\n  demo_share: 0.25\n"),
            "exp.yaml:2: train.demo_share: needs demonstrations: train.warmup_policy rule and "
            "train.random_steps above 0 (the warm-up's steps are the demonstrations)");
  // With the rule driver's warm-up the share is accepted up to 0.9.
  EXPECT_NO_THROW(gin::parse_config("train:\n  warmup_policy: rule\n  demo_share: 0.25\n",
                                    "exp.yaml", {}));
  EXPECT_NE(config_error("train:\n  warmup_policy: rule\n  demo_share: 0.95\n")
                .find("train.demo_share"),
            std::string::npos);
  // The cloning term needs demonstrations in the batches.
  EXPECT_EQ(config_error("train:\n  demo_bc_weight: 1\n"),
            "exp.yaml:2: train.demo_bc_weight: needs demonstrations in the batches: "
            "train.demo_share above 0");
}

TEST(ConfigErrors, EvenTemporalKernel) {
  EXPECT_EQ(config_error("model:\n  temporal_kernel: 4\n"),
            "exp.yaml:2: model.temporal_kernel: must be odd (same padding), got 4");
}

TEST(ConfigErrors, MaxPoolHiddenNeedsTheMaxPoolHead) {
  EXPECT_EQ(config_error("model:\n  head: dap\n  maxpool_hidden: 64\n"),
            "exp.yaml:3: model.maxpool_hidden: is for model.head maxpool, the head is 'dap'");
}

TEST(ConfigErrors, SingleFrameAlgorithmsTakeNoEncoder) {
  // Checked when the file is read (gin config), not first when make_agent builds the agent.
  EXPECT_EQ(config_error("model:\n  encoder: none\nalgo:\n  name: sac\n", {"model.encoder=social"}),
            "--set model.encoder=social: model.encoder: 'social' is not allowed with algo.name "
            "sac (the single-frame state): allowed: none; for a social context use algo.name gin "
            "with algo.cost_constraint false");
  EXPECT_EQ(config_error("model:\n  encoder: vgru\nalgo:\n  name: wcsac\n"),
            "exp.yaml:2: model.encoder: 'vgru' is not allowed with algo.name wcsac (the "
            "single-frame state): allowed: none; for a social context use algo.name gin");
  // The file does not name the encoder (the default, social): the algorithm it names is blamed.
  EXPECT_EQ(config_error("algo:\n  name: sac\n"),
            "exp.yaml:2: algo.name: 'sac' is not allowed with model.encoder social: the "
            "single-frame state needs model.encoder none; for a social context use algo.name gin "
            "with algo.cost_constraint false");
  EXPECT_NO_THROW(gin::parse_config("model:\n  encoder: none\nalgo:\n  name: wcsac\n", "ok.yaml"));
}

TEST(ConfigErrors, GinNeedsASocialContext) {
  EXPECT_EQ(config_error("model:\n  encoder: none\n"),
            "exp.yaml:2: model.encoder: 'none' is not allowed with algo.name gin: allowed: social, "
            "vgru, random_noise, hmm; for the single-frame state use algo.name sac or wcsac");
  EXPECT_EQ(config_error("seed: 3\n", {"algo.name=gin", "model.encoder=none"}),
            "--set model.encoder=none: model.encoder: 'none' is not allowed with algo.name gin: "
            "allowed: social, vgru, random_noise, hmm; for the single-frame state use algo.name "
            "sac or wcsac");
  for (const char* encoder : {"social", "vgru", "random_noise", "hmm"})
    EXPECT_NO_THROW(
        gin::parse_config(std::string("model:\n  encoder: ") + encoder + "\n", "ok.yaml"))
        << encoder;
}

TEST(ConfigErrors, MalformedYaml) {
  const std::string msg = config_error("env:\n  dt: [0.1\n");
  EXPECT_EQ(msg.rfind("exp.yaml:", 0), 0u) << msg;
  EXPECT_NE(msg.find("malformed YAML"), std::string::npos) << msg;
}

TEST(ConfigErrors, SectionThatIsNotAMapping) {
  EXPECT_EQ(config_error("seed: 2\nenv: 5\n"),
            "exp.yaml:2: env: expected a mapping of keys, got '5'");
}

TEST(ConfigErrors, TopLevelNotAMapping) {
  const std::string msg = config_error("- a\n- b\n");
  EXPECT_EQ(msg.rfind("exp.yaml:1: expected a mapping of sections (seed, env, features, model, "
                      "algo, train, eval, log",
                      0),
            0u)
      << msg;
  EXPECT_NE(msg.find("), got a list"), std::string::npos) << msg;
}

TEST(ConfigErrors, MissingFileNamesThePath) {
  try {
    gin::load_config("/nonexistent/dir/exp.yaml");
    FAIL() << "no error";
  } catch (const gin::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/dir/exp.yaml: cannot open configuration file (missing or unreadable)");
  }
}

// ---- --set overrides go through the same checks ----

TEST(ConfigOverrides, OverrideWins) {
  const gin::Config c =
      gin::parse_config("env:\n  dt: 0.1\n", "exp.yaml", {"env.dt=0.05", "seed=9"});
  EXPECT_DOUBLE_EQ(c.env.dt, 0.05);
  EXPECT_EQ(c.seed, 9u);
}

TEST(ConfigOverrides, OverrideCreatesMissingSection) {
  const gin::Config c = gin::parse_config("", "exp.yaml", {"env.reward.success=3"});
  EXPECT_DOUBLE_EQ(c.env.reward.success, 3.0);
}

TEST(ConfigOverrides, OverrideUnknownKey) {
  EXPECT_EQ(config_error("", {"env.dtt=3"}),
            "--set env.dtt=3: unknown key 'env.dtt' (did you mean 'env.dt'?)");
}

TEST(ConfigOverrides, OverrideOutOfRange) {
  EXPECT_EQ(config_error("env:\n  dt: 0.1\n", {"env.dt=-1"}),
            "--set env.dt=-1: env.dt: -1 is out of range: allowed (0.0, 1.0]");
}

TEST(ConfigOverrides, OverrideWithoutEquals) {
  EXPECT_EQ(config_error("", {"env.dt"}), "--set env.dt: expected section.key=value");
}

// ---- round trip ----

TEST(Config, RoundTripThroughYaml) {
  gin::Config c;
  c.seed = 123456789012345ULL;
  c.env.dt = 0.05;
  c.env.net_file = "a \"quoted\" path.net.xml";
  c.env.reward.heading = 0.123456789;
  c.features.wedge = false;
  c.features.normalization = gin::NormalizationKind::symmetric;
  c.algo.lr = 3e-4;
  c.algo.lr_decay_steps = 1234567;
  c.log.method = "GIN-B7";
  c.model.encoder = gin::EncoderKind::random_noise;
  c.model.head = gin::HeadKind::maxpool;
  const std::string text = gin::to_yaml(c);
  const gin::Config back = gin::parse_config(text, "resolved.yaml");
  EXPECT_EQ(gin::to_yaml(back), text);
  EXPECT_EQ(back.seed, c.seed);
  EXPECT_EQ(back.env.net_file, c.env.net_file);
  EXPECT_EQ(back.env.reward.heading, c.env.reward.heading);
  EXPECT_EQ(back.algo.lr, c.algo.lr);
  EXPECT_EQ(back.features.wedge, false);
  EXPECT_EQ(back.log.method, "GIN-B7");
  EXPECT_EQ(back.model.encoder, gin::EncoderKind::random_noise);
  EXPECT_EQ(back.model.head, gin::HeadKind::maxpool);
}

TEST(Config, ShippedConfigsAreValid) {
  int count = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(GIN_SOURCE_DIR) +
                                                                     "/experiments/configs")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(gin::load_config(e.path().string())) << e.path();
    ++count;
  }
  EXPECT_GE(count, 3 + 3 + 8);  // CPU presets, paper presets, Table IV ablations
}

TEST(Config, KeysAreListedInFileOrder) {
  const auto keys = gin::config_keys();
  ASSERT_FALSE(keys.empty());
  EXPECT_EQ(keys.front(), "seed");
  EXPECT_NE(std::find(keys.begin(), keys.end(), "env.reward.success"), keys.end());
}

TEST(Config, EditDistance) {
  EXPECT_EQ(gin::edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(gin::edit_distance("", "abc"), 3u);
  EXPECT_EQ(gin::edit_distance("same", "same"), 0u);
}

}  // namespace
