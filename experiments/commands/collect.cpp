// `gin collect CONFIG --episodes N --out FILE [--seed S] [--successes K] [--workers W]`: rule-driver
// demonstrations for the offline prediction baselines, in the format of docs/FORMATS.md.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <vector>
#include <memory>

#include "algos/demonstrations.h"
#include "envs/env_pool.h"
#include "envs/navigation_env.h"
#include "envs/rule_driver.h"
#include "experiments/cli.h"
#include "experiments/episode_runner.h"
#include "experiments/commands/collect.h"
#include "experiments/commands/commands.h"
#include "gin/config.h"
#include "gin/error.h"
#include "gin/seed.h"
#include "experiments/simulators.h"

namespace gin::experiments {

algos::DemonstrationSet collect_demonstrations(
    const Config& config, int episodes, std::uint64_t seed, int successes_wanted, int max_episodes,
    const std::function<void(int, const algos::DemonstrationEpisode&)>& on_episode, int workers) {
  if (episodes < 1 && successes_wanted < 1)
    throw UsageError("gin collect: --episodes or --successes must be at least 1");
  const int to_run = successes_wanted > 0 ? max_episodes : episodes;
  envs::EnvPool pool(config.env, seed, std::max(1, std::min(workers, to_run)),
                     simulator_options(""));
  std::vector<envs::RuleDriver> drivers(static_cast<std::size_t>(pool.size()),
                                        envs::RuleDriver(config.env, pool.env(0).network()));
  std::vector<std::vector<Frame>> frames(static_cast<std::size_t>(pool.size()));  // per env
  std::map<int, std::vector<Frame>> ended;  // per episode, until its turn
  const std::uint64_t episode_root = derive_seed(seed, "collect");
  algos::DemonstrationSet set;
  set.dt = config.env.dt;
  int successes = 0;
  EpisodeCallbacks cb;
  cb.seed = [&](int k) { return derive_seed(episode_root, static_cast<std::uint64_t>(k)); };
  cb.act = [&](int env, int, const envs::Observation& obs, bool first) {
    auto& f = frames[static_cast<std::size_t>(env)];
    if (first) f = {obs.frame};
    return drivers[static_cast<std::size_t>(env)].act(obs, pool.env(env).route());
  };
  cb.on_step = [&](int env, int, const envs::Observation&, const std::array<double, 2>&,
                   const envs::StepResult& r) {
    frames[static_cast<std::size_t>(env)].push_back(r.observation.frame);
  };
  cb.on_end = [&](const EpisodeEnd& end) {
    ended[end.episode] = std::move(frames[static_cast<std::size_t>(end.env)]);
  };
  cb.in_order = [&](const EpisodeEnd& end) {
    algos::DemonstrationEpisode e;
    static_cast<EpisodeSummary&>(e) = end.summary;
    e.seed = cb.seed(end.episode);
    e.frames = std::move(ended[end.episode]);
    ended.erase(end.episode);
    successes += e.success ? 1 : 0;
    if (on_episode) on_episode(end.episode, e);
    set.episodes.push_back(std::move(e));
    return successes_wanted <= 0 || successes < successes_wanted;
  };
  run_episodes(pool, to_run, cb);
  if (successes_wanted > 0 && successes < successes_wanted)
    throw DataError("gin collect: only " + std::to_string(successes) + " of " +
                    std::to_string(successes_wanted) + " successful episodes in " +
                    std::to_string(max_episodes) + " tries");
  return set;
}

void add_collect_command(CLI::App& app) {
  struct Args {
    ConfigArgs config;
    int episodes = 0;
    int successes = 0;
    int max_episodes = 0;
    std::string out;
    long long seed = -1;
    SimulationArgs simulation;
  };
  auto args = std::make_shared<Args>();
  auto* cmd =
      app.add_subcommand("collect",
                         "rule-driver demonstrations: gin collect CONFIG --episodes N --out FILE "
                         "(or --successes K: run until K episodes reached the goal)");
  add_config_args(*cmd, args->config);
  cmd->add_option("--episodes", args->episodes, "number of episodes (successes and failures)");
  cmd->add_option("--successes", args->successes,
                  "keep running until this many successful episodes; only those are written");
  cmd->add_option("--max-episodes", args->max_episodes,
                  "with --successes: give up after this many episodes (default 3 x successes)");
  cmd->add_option("--out", args->out, "demonstration file to write (docs/FORMATS.md)")->required();
  cmd->add_option("--seed", args->seed, "root seed (default: the config's seed)");
  add_simulation_args(*cmd, args->simulation, false);
  cmd->callback([args]() {
    if ((args->episodes > 0) == (args->successes > 0))
      throw UsageError("gin collect: give exactly one of --episodes N or --successes K");
    const Config config = load_config(args->config.path, args->config.overrides);
    setup_logging(config.log.level);
    const std::uint64_t seed =
        args->seed >= 0 ? static_cast<std::uint64_t>(args->seed) : config.seed;
    const int max_episodes =
        args->max_episodes > 0 ? args->max_episodes : 3 * std::max(1, args->successes);
    const auto start = std::chrono::steady_clock::now();
    algos::DemonstrationSet set = collect_demonstrations(
        config, args->episodes, seed, args->successes, max_episodes,
        [](int k, const algos::DemonstrationEpisode& e) {
          std::printf(
              "episode=%d frames=%zu return=%.3f distance=%.1f success=%d collision=%d "
              "reason=%s\n",
              k, e.frames.size(), e.episode_return, e.distance, e.success ? 1 : 0,
              e.collision ? 1 : 0, config::name_of(e.reason));
          std::fflush(stdout);
        },
        resolve_workers(args->simulation));
    const int tried = static_cast<int>(set.episodes.size());
    if (args->successes > 0) {
      std::vector<algos::DemonstrationEpisode> kept;
      for (auto& e : set.episodes)
        if (e.success) kept.push_back(std::move(e));
      set.episodes = std::move(kept);
    }
    algos::write_demonstrations(args->out, set);
    int successes = 0, collisions = 0;
    for (const auto& e : set.episodes) {
      successes += e.success ? 1 : 0;
      collisions += e.collision ? 1 : 0;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "wrote %s: episodes=%zu (of %d run) successes=%d collisions=%d frames=%ld "
        "seconds=%.1f\n",
        args->out.c_str(), set.episodes.size(), tried, successes, collisions, set.frame_count(),
        seconds);
  });
}

}  // namespace gin::experiments
