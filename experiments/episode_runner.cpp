#include "experiments/episode_runner.h"

#include <sched.h>

#include <algorithm>
#include <map>
#include <thread>
#include <vector>

#include "envs/env_pool.h"
#include "envs/navigation_env.h"
#include "gin/error.h"

namespace gin::experiments {
namespace {

enum class Awaiting { kNothing, kReset, kStep };

struct Slot {
  Awaiting awaiting = Awaiting::kNothing;
  int episode = -1;
  envs::Observation observation;
  std::array<double, 2> action{};
  EpisodeSummary summary;
};

/// One run_episodes call: the environments' slots and the episodes' order.
struct EpisodeRun {
  envs::EnvPool& pool;
  int episodes;
  const EpisodeCallbacks& cb;
  std::vector<Slot> slots;
  std::map<int, EpisodeEnd> ended;  // waiting for their turn in episode order
  int next_episode = 0, next_in_order = 0;
  bool stopped = false;
  long steps = 0;

  EpisodeRun(envs::EnvPool& pool_, int episodes_, const EpisodeCallbacks& cb_)
      : pool(pool_), episodes(episodes_), cb(cb_), slots(static_cast<std::size_t>(pool_.size())) {}

  void start(int env) {
    Slot& s = slots[static_cast<std::size_t>(env)];
    if (stopped || next_episode >= episodes) {
      s.awaiting = Awaiting::kNothing;
      return;
    }
    s.episode = next_episode++;
    s.summary = EpisodeSummary{};
    s.awaiting = Awaiting::kReset;
    pool.send_reset(env, cb.seed(s.episode));
  }

  void act_and_send(int env, bool first) {
    Slot& s = slots[static_cast<std::size_t>(env)];
    s.action = cb.act(env, s.episode, s.observation, first);
    s.awaiting = Awaiting::kStep;
    pool.send_step(env, s.action);
  }

  void finish(int env, std::string error) {
    Slot& s = slots[static_cast<std::size_t>(env)];
    EpisodeEnd end{s.episode, env, std::move(s.summary), std::move(error)};
    if (!end.error.empty()) end.summary.reason = EndReason::sim_error;
    if (cb.on_end) cb.on_end(end);
    ended.emplace(end.episode, std::move(end));
    for (auto it = ended.find(next_in_order); it != ended.end(); it = ended.find(next_in_order)) {
      if (!stopped && cb.in_order && !cb.in_order(it->second)) stopped = true;
      ended.erase(it);
      ++next_in_order;
    }
    start(env);
  }

  /// Receives the reply environment `env` awaits and sends what follows it.
  void serve(int env) {
    Slot& s = slots[static_cast<std::size_t>(env)];
    if (s.awaiting == Awaiting::kReset) {
      envs::EnvPool::ResetOutcome r = pool.receive_reset(env);
      if (!r.ok()) {
        finish(env, std::move(r.error));
        return;
      }
      if (stopped) {  // abandoned
        s.awaiting = Awaiting::kNothing;
        return;
      }
      s.observation = std::move(r.observation);
      act_and_send(env, true);
      return;
    }
    envs::EnvPool::StepOutcome r = pool.receive_step(env);
    if (!r.ok()) {
      finish(env, std::move(r.error));
      return;
    }
    ++steps;
    if (stopped) {
      s.awaiting = Awaiting::kNothing;
      return;
    }
    if (cb.on_step) cb.on_step(env, s.episode, s.observation, s.action, r.result);
    if (envs::add_step(s.summary, r.result)) {
      finish(env, "");
      return;
    }
    s.observation = std::move(r.result.observation);
    act_and_send(env, false);
  }
};

}  // namespace

int default_workers() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

long run_episodes(envs::EnvPool& pool, int episodes, const EpisodeCallbacks& cb) {
  GIN_CHECK(cb.seed && cb.act, "run_episodes needs the seed and act callbacks");
  EpisodeRun run(pool, episodes, cb);
  for (int env = 0; env < pool.size(); ++env) run.start(env);
  for (bool busy = true; busy;) {
    busy = false;
    for (int env = 0; env < pool.size(); ++env) {
      if (run.slots[static_cast<std::size_t>(env)].awaiting == Awaiting::kNothing) continue;
      busy = true;
      run.serve(env);
    }
  }
  return run.steps;
}

}  // namespace gin::experiments
