#pragma once
// Training and evaluation loops over the toy environments, written against the agent's API only
// (the same loop the runner uses).
#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

#include "algos/agent.h"
#include "algos/wcsac.h"
#include "tests/fixtures/toy_envs.h"

namespace gin::algos::toy_loop {

struct EpisodeSummary {
  double mean_return = 0.0;
  double mean_cost = 0.0;
  double mean_action0 = 0.0;          ///< mean of action[0] over every step
  std::vector<double> episode_costs;  ///< one per episode, in order

  /// The mean of the worst `fraction` of the episode costs (the empirical CVaR).
  double worst_cost_mean(double fraction) const {
    std::vector<double> sorted = episode_costs;
    std::sort(sorted.begin(), sorted.end(), std::greater<double>());
    const std::size_t n =
        std::max<std::size_t>(1, static_cast<std::size_t>(fraction * sorted.size()));
    double sum = 0.0;
    for (std::size_t i = 0; i < n && i < sorted.size(); ++i) sum += sorted[i];
    return sorted.empty() ? 0.0 : sum / static_cast<double>(std::min(n, sorted.size()));
  }
};

struct TrainSchedule {
  long steps = 2000;
  long random_steps = 500;
  long update_after = 500;
};

/// Runs `schedule.steps` env steps with one update per step after update_after.
inline void train(Wcsac& agent, toy::Env& env, const TrainSchedule& schedule, std::uint64_t seed) {
  std::uint64_t episode = 0;
  toy::Observation obs = env.reset(seed * 1000 + episode);
  ActingState acting;
  for (long step = 0; step < schedule.steps; ++step) {
    const ActMode mode = step < schedule.random_steps ? ActMode::kUniform : ActMode::kSample;
    const ActResult act = agent.act(acting, obs.frame, obs.path, mode);
    const toy::StepResult r = env.step(act.action);
    agent.observe({obs.frame, obs.path, act.action, r.reward, r.cost, act.aux_cost, r.terminated,
                   r.truncated, r.observation.frame, r.observation.path});
    if (step >= schedule.update_after) agent.update();
    if (r.terminated || r.truncated) {
      obs = env.reset(seed * 1000 + ++episode);
      acting.reset();
    } else {
      obs = r.observation;
    }
  }
}

/// Episodes seeded seed, seed + 1, ... of a policy: `begin()` at each reset, then
/// `policy(observation) -> Action` per step.
template <class Begin, class Policy>
EpisodeSummary evaluate_policy(toy::Env& env, int episodes, std::uint64_t seed, Begin begin,
                               Policy policy) {
  EpisodeSummary s;
  long steps = 0;
  for (int e = 0; e < episodes; ++e) {
    toy::Observation obs = env.reset(seed + e);
    begin();
    double cost = 0.0;
    for (int t = 0; t < env.max_steps(); ++t) {
      const replay::Action action = policy(obs);
      const toy::StepResult r = env.step(action);
      s.mean_return += r.reward;
      cost += r.cost;
      s.mean_action0 += action[0];
      ++steps;
      if (r.terminated || r.truncated) break;
      obs = r.observation;
    }
    s.mean_cost += cost;
    s.episode_costs.push_back(cost);
  }
  s.mean_return /= episodes;
  s.mean_cost /= episodes;
  s.mean_action0 /= std::max(1L, steps);
  return s;
}

/// Deterministic episodes of the agent (no learning).
inline EpisodeSummary evaluate(Wcsac& agent, toy::Env& env, int episodes, std::uint64_t seed) {
  ActingState acting;
  return evaluate_policy(
      env, episodes, seed, [&] { acting.reset(); },
      [&](const toy::Observation& o) {
        return agent.act(acting, o.frame, o.path, ActMode::kDeterministic).action;
      });
}

/// A trivial policy that always takes `action`: what a learning threshold must beat.
inline EpisodeSummary evaluate_constant(toy::Env& env, const replay::Action& action, int episodes,
                                        std::uint64_t seed) {
  return evaluate_policy(
      env, episodes, seed, [] {}, [&](const toy::Observation&) { return action; });
}

}  // namespace gin::algos::toy_loop
