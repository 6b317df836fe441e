#include "experiments/commands/rollout.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "envs/env_pool.h"
#include "envs/navigation_env.h"
#include "envs/rule_driver.h"
#include "experiments/cli.h"
#include "experiments/episode_runner.h"
#include "gin/error.h"
#include "gin/random.h"
#include "gin/seed.h"
#include "experiments/simulators.h"

namespace gin::experiments {
namespace {

/// Uniform in [-1, 1] from a 64-bit engine (same sequence on every platform).
double uniform_action(std::mt19937_64& rng) { return -1.0 + 2.0 * unit_uniform(rng); }

void print_episode(int index, const EpisodeSummary& e) {
  std::printf(
      "episode=%d return=%.3f cost=%.3f distance=%.1f steps=%d success=%d collision=%d "
      "reason=%s\n",
      index, e.episode_return, e.cost, e.distance, e.steps, e.success ? 1 : 0, e.collision ? 1 : 0,
      config::name_of(e.reason));
  if (e.collision)
    std::printf(
        "  collision side=%s ego_speed=%.1f other_speed=%.1f x=%.1f y=%.1f in_junction=%d\n",
        e.collision_detail.side.c_str(), e.collision_detail.ego_speed,
        e.collision_detail.other_speed, e.collision_detail.x, e.collision_detail.y,
        e.collision_detail.in_junction ? 1 : 0);
  std::fflush(stdout);
}

}  // namespace

RolloutResult run_rollout(const Config& config, const std::string& policy, int episodes,
                          std::uint64_t seed, void (*on_episode)(int index, const EpisodeSummary&),
                          const RolloutOptions& options) {
  if (policy != "random" && policy != "rule" && policy != "full" && policy != "stand")
    throw UsageError("--policy must be random, rule, full or stand, got '" + policy +
                     "' (exported policies run with gin-drive)");
  if (episodes < 1) throw UsageError("--episodes must be at least 1");
  envs::EnvPool pool(config.env, seed, std::max(1, std::min(options.workers, episodes)),
                     simulator_options("", options.gui));
  // Per environment: the rule driver and the random generator of the episode it runs.
  std::vector<envs::RuleDriver> drivers(static_cast<std::size_t>(pool.size()),
                                        envs::RuleDriver(config.env, pool.env(0).network()));
  std::vector<std::mt19937_64> rngs(static_cast<std::size_t>(pool.size()));
  const std::uint64_t episode_root = derive_seed(seed, "rollout");
  const std::uint64_t explore_root = derive_seed(seed, "explore");
  RolloutResult result;
  EpisodeCallbacks cb;
  cb.seed = [&](int k) { return derive_seed(episode_root, static_cast<std::uint64_t>(k)); };
  cb.act = [&](int env, int k, const envs::Observation& obs, bool first) {
    const auto e = static_cast<std::size_t>(env);
    if (policy == "rule") return drivers[e].act(obs, pool.env(env).route());
    if (policy == "full" || policy == "stand") {
      // The trivial policies: the rule driver's steering, full throttle or full brake.
      std::array<double, 2> a = drivers[e].act(obs, pool.env(env).route());
      a[0] = policy == "full" ? 1.0 : -1.0;
      return a;
    }
    if (first) rngs[e].seed(derive_seed(explore_root, static_cast<std::uint64_t>(k)));
    const double acc = uniform_action(rngs[e]);
    return std::array<double, 2>{acc, uniform_action(rngs[e])};
  };
  cb.in_order = [&](const EpisodeEnd& end) {
    // A simulator failure ends that episode only (reason sim_error); the rollout goes on.
    if (!end.error.empty())
      std::fprintf(stderr, "rollout episode %d: lost to sim_error: %s\n", end.episode,
                   end.error.c_str());
    result.episodes.push_back(end.summary);
    if (on_episode != nullptr) on_episode(end.episode, end.summary);
    return true;
  };
  const auto start = std::chrono::steady_clock::now();
  result.env_steps = run_episodes(pool, episodes, cb);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
    SimulationArgs simulation;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "rollout",
      "run episodes without training: gin rollout CONFIG --policy random|rule|full|stand "
      "[--episodes N] [--seed S] [--workers K] [--gui]");
  add_config_args(*cmd, args->config);
  cmd->add_option(
         "--policy", args->policy,
         "random, rule (pure pursuit + gap keeping), full or stand (the rule driver's steering "
         "at full throttle or full brake: the trivial policies)")
      ->capture_default_str();
  cmd->add_option("--episodes", args->episodes, "number of episodes")->capture_default_str();
  cmd->add_option("--seed", args->seed, "root seed (default: the config's seed)");
  add_simulation_args(*cmd, args->simulation, true);
  cmd->callback([args]() {
    RolloutOptions options;
    options.workers = resolve_workers(args->simulation);
    options.gui = args->simulation.gui;
    const Config config = load_config(args->config.path, args->config.overrides);
    const std::uint64_t seed =
        args->seed >= 0 ? static_cast<std::uint64_t>(args->seed) : config.seed;
    const RolloutResult r =
        run_rollout(config, args->policy, args->episodes, seed, &print_episode, options);
    std::printf("summary policy=%s %s\n", args->policy.c_str(),
                format_metrics_line(r.metrics).c_str());
    std::printf("%s\n", format_collision_counts(count_collisions(r.episodes)).c_str());
    std::printf("%s\n",
                format_scene_counts(count_scene(r.episodes, config.features.nodes - 1)).c_str());
    std::printf("env_steps=%lld seconds=%.3f steps_per_second=%.1f workers=%d\n", r.env_steps,
                r.seconds, r.steps_per_second, options.workers);
  });
}

}  // namespace gin::experiments
