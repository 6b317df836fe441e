#include "experiments/commands/rollout.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>

#include "envs/navigation_env.h"
#include "envs/rule_driver.h"
#include "experiments/cli.h"
#include "gin/error.h"
#include "gin/seed.h"

namespace gin::experiments {
namespace {

/// Uniform in [-1, 1] from a 64-bit engine (same sequence on every platform).
double uniform_action(std::mt19937_64& rng) {
  return -1.0 + 2.0 * static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

void print_episode(int index, const EpisodeSummary& e) {
  std::printf("episode=%d return=%.3f cost=%.3f distance=%.1f steps=%d success=%d collision=%d "
              "reason=%s\n",
              index, e.episode_return, e.cost, e.distance, e.steps, e.success ? 1 : 0,
              e.collision ? 1 : 0, e.reason.c_str());
  std::fflush(stdout);
}

}  // namespace

RolloutResult run_rollout(const Config& config, const std::string& policy, int episodes,
                          std::uint64_t seed,
                          void (*on_episode)(int index, const EpisodeSummary&)) {
  if (policy != "random" && policy != "rule")
    throw UsageError("--policy must be 'random' or 'rule', got '" + policy +
                     "' (exported policies run with gin-drive)");
  if (episodes < 1) throw UsageError("--episodes must be at least 1");
  envs::NavigationEnv env(config.env, seed);
  envs::RuleDriver driver(config.env, env.network());
  std::mt19937_64 rng(derive_seed(seed, "explore"));
  const std::uint64_t episode_root = derive_seed(seed, "rollout");
  RolloutResult result;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < episodes; ++k) {
    envs::Observation obs = env.reset(derive_seed(episode_root, static_cast<std::uint64_t>(k)));
    EpisodeSummary summary;
    for (;;) {
      std::array<double, 2> action;
      if (policy == "rule") {
        action = driver.act(obs, env.route());
      } else {
        action = {uniform_action(rng), uniform_action(rng)};
      }
      const envs::StepResult r = env.step(action);
      ++result.env_steps;
      obs = r.observation;
      if (envs::add_step(summary, r)) break;
    }
    result.episodes.push_back(summary);
    if (on_episode != nullptr) on_episode(k, summary);
  }
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.steps_per_second = result.seconds > 0.0 ? result.env_steps / result.seconds : 0.0;
  result.metrics = aggregate(result.episodes);
  return result;
}

void add_rollout_command(CLI::App& app) {
  struct Args {
    ConfigArgs config;
    std::string policy = "rule";
    int episodes = 10;
    long long seed = -1;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "rollout", "run episodes without training: gin rollout CONFIG --policy random|rule "
                 "[--episodes N] [--seed S]");
  add_config_args(*cmd, args->config);
  cmd->add_option("--policy", args->policy, "random or rule (pure pursuit + gap keeping)")
      ->capture_default_str();
  cmd->add_option("--episodes", args->episodes, "number of episodes")->capture_default_str();
  cmd->add_option("--seed", args->seed, "root seed (default: the config's seed)");
  cmd->callback([args]() {
    const Config config = load_config(args->config.path, args->config.overrides);
    const std::uint64_t seed =
        args->seed >= 0 ? static_cast<std::uint64_t>(args->seed) : config.seed;
    const RolloutResult r =
        run_rollout(config, args->policy, args->episodes, seed, &print_episode);
    std::printf("summary policy=%s %s\n", args->policy.c_str(),
                format_metrics_line(r.metrics).c_str());
    std::printf("env_steps=%lld seconds=%.3f steps_per_second=%.1f\n", r.env_steps, r.seconds,
                r.steps_per_second);
  });
}

}  // namespace gin::experiments
