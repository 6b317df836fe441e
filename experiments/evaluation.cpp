#include "experiments/evaluation.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <map>
#include <memory>
#include <sstream>

#include "algos/agent.h"
#include "algos/wcsac.h"
#include "envs/env_pool.h"
#include "envs/navigation_env.h"
#include "experiments/episode_runner.h"
#include "gin/seed.h"

namespace gin::experiments {
namespace {

/// One evaluation step as the prediction store records it.
struct StoredStep {
  Frame frame, next_frame;
  replay::PathFeatures path{}, next_path{};
  replay::Action action{};
  double reward = 0.0, cost = 0.0;
  bool terminated = false, truncated = false;
};

/// A frame store for the evaluation's prediction windows (GIN only).
std::unique_ptr<replay::FrameStore> prediction_store(algos::Wcsac& agent, const Config& config,
                                                     int episodes) {
  replay::FrameStoreOptions o = agent.replay().options();
  o.capacity = static_cast<long>(episodes) *
               static_cast<long>(std::ceil(config.env.max_episode_seconds / config.env.dt) + 2);
  o.seed = derive_seed(config.seed, "eval_replay");
  return std::make_unique<replay::FrameStore>(o);
}

/// Masked ADE over all prediction windows of the evaluation episodes, in chunks.
void add_prediction_error(algos::Wcsac& agent, replay::FrameStore& store,
                          EvaluationResult& result) {
  std::vector<long> all;
  for (long i = 0; i < store.records(); ++i)
    if (store.has_transition(i)) all.push_back(i);
  double weighted = 0.0;
  long counted = 0;
  constexpr std::size_t kChunk = 256;
  for (std::size_t i = 0; i < all.size(); i += kChunk) {
    std::vector<long> part(all.begin() + i, all.begin() + std::min(all.size(), i + kChunk));
    const replay::SampledBatch batch = store.gather(part);
    const auto [loss, ade] = agent.evaluate_prediction(batch);
    weighted += ade * batch.size();
    counted += static_cast<long>(batch.size());
  }
  if (counted > 0) {
    result.has_prediction = true;
    result.ade = weighted / counted;
  }
}

}  // namespace

std::uint64_t eval_episode_seed(std::uint64_t seed, int k) {
  return derive_seed(derive_seed(seed, "eval"), static_cast<std::uint64_t>(k));
}

EvaluationResult evaluate(algos::Wcsac& agent, envs::EnvPool& pool, const Config& config,
                          int episodes) {
  EvaluationResult result;
  // Agents with a predictor also report the masked ADE of their predictions on the episodes.
  std::unique_ptr<replay::FrameStore> store;
  if (agent.has_predictor()) store = prediction_store(agent, config, episodes);
  const auto envs = static_cast<std::size_t>(pool.size());
  std::vector<algos::ActingState> acting(envs);
  std::vector<std::vector<StoredStep>> steps(envs);  // per environment, its episode so far
  std::map<int, std::vector<StoredStep>> ended;      // per episode, until its turn
  std::vector<EpisodeSummary> evaluated;             // the episodes not lost to the simulator

  EpisodeCallbacks cb;
  cb.seed = [&](int k) { return eval_episode_seed(config.seed, k); };
  cb.act = [&](int env, int, const envs::Observation& obs, bool first) {
    auto& state = acting[static_cast<std::size_t>(env)];
    if (first) {
      state.reset();
      steps[static_cast<std::size_t>(env)].clear();
    }
    return agent.act(state, obs.frame, obs.path_features, algos::ActMode::kDeterministic).action;
  };
  if (store)
    cb.on_step = [&](int env, int, const envs::Observation& before,
                     const std::array<double, 2>& action, const envs::StepResult& r) {
      steps[static_cast<std::size_t>(env)].push_back(
          {before.frame, r.observation.frame, before.path_features, r.observation.path_features,
           action, r.reward, r.cost, r.terminated, r.truncated});
    };
  cb.on_end = [&](const EpisodeEnd& end) {
    auto& mine = steps[static_cast<std::size_t>(end.env)];
    if (store) ended[end.episode] = std::move(mine);
    mine.clear();
  };
  cb.in_order = [&](const EpisodeEnd& end) {
    // A simulator failure (SUMO raising, its process lost) loses the episode, not the
    // evaluation; the environment's next reset starts a new simulator.
    if (!end.error.empty())
      spdlog::warn("evaluation episode {}: lost to sim_error: {}", end.episode, end.error);
    else if (end.summary.reason == EndReason::sim_error)
      spdlog::warn("evaluation episode {}: lost to sim_error at step {}", end.episode,
                   end.summary.steps);
    if (end.summary.reason == EndReason::sim_error)
      result.sim_error_episodes += 1;
    else
      evaluated.push_back(end.summary);
    result.episodes.push_back(end.summary);
    if (store) {
      for (const StoredStep& s : ended[end.episode])
        store->add(s.frame, s.path, s.action, s.reward, s.cost, s.terminated, s.truncated,
                   s.next_frame, s.next_path);
      ended.erase(end.episode);
    }
    return true;
  };
  run_episodes(pool, episodes, cb);
  result.metrics = aggregate(evaluated);
  if (store && store->transitions() > 0)
    add_prediction_error(agent, *store, result);
  return result;
}

std::string evaluation_json(const EvaluationResult& r, long step, const std::string& checkpoint) {
  std::ostringstream os;
  os.precision(10);
  os << "{\"step\": " << step << ", \"checkpoint\": \"" << checkpoint
     << "\", \"metrics\": " << metrics_to_json(r.metrics);
  if (r.has_prediction) os << ", \"ade\": " << r.ade << ", \"fde\": " << r.fde;
  os << ", \"sim_error_episodes\": " << r.sim_error_episodes;
  os << ", \"episodes\": [";
  for (std::size_t i = 0; i < r.episodes.size(); ++i) {
    const auto& e = r.episodes[i];
    os << (i ? ", " : "") << "{\"return\": " << e.episode_return << ", \"cost\": " << e.cost
       << ", \"distance\": " << e.distance << ", \"steps\": " << e.steps
       << ", \"success\": " << (e.success ? "true" : "false")
       << ", \"collision\": " << (e.collision ? "true" : "false") << ", \"reason\": \""
       << config::name_of(e.reason) << "\"";
    if (e.collision) {
      const CollisionDetail& d = e.collision_detail;
      os << ", \"collision_detail\": {\"side\": \"" << d.side
         << "\", \"ego_speed\": " << d.ego_speed << ", \"other_speed\": " << d.other_speed
         << ", \"x\": " << d.x << ", \"y\": " << d.y << ", \"heading\": " << d.heading
         << ", \"in_junction\": " << (d.in_junction ? "true" : "false") << "}";
    }
    os << "}";
  }
  os << "]}\n";
  return os.str();
}

}  // namespace gin::experiments
