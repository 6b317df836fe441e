#pragma once
// Training and evaluation loops over the toy environments, written against the Agent API only
// (the same loop the runner uses).
#include <cstdint>

#include "algos/agent.h"
#include "algos/toy_envs.h"

namespace gin::algos::toy_loop {

struct EpisodeSummary {
  double mean_return = 0.0;
  double mean_cost = 0.0;
};

struct TrainSchedule {
  long steps = 2000;
  long random_steps = 500;
  long update_after = 500;
};

/// Runs `schedule.steps` env steps with one update per step after update_after.
inline void train(Agent& agent, toy::Env& env, const TrainSchedule& schedule, std::uint64_t seed) {
  std::uint64_t episode = 0;
  toy::Observation obs = env.reset(seed * 1000 + episode);
  agent.begin_episode();
  for (long step = 0; step < schedule.steps; ++step) {
    const ActMode mode = step < schedule.random_steps ? ActMode::kUniform : ActMode::kSample;
    const ActResult act = agent.act(obs.frame, obs.path, mode);
    const toy::StepResult r = env.step(act.action);
    agent.observe({obs.frame, obs.path, act.action, r.reward, r.cost, r.terminated, r.truncated,
                   r.observation.frame, r.observation.path});
    if (step >= schedule.update_after) agent.update();
    if (r.terminated || r.truncated) {
      obs = env.reset(seed * 1000 + ++episode);
      agent.begin_episode();
    } else {
      obs = r.observation;
    }
  }
}

/// Deterministic episodes (no learning).
inline EpisodeSummary evaluate(Agent& agent, toy::Env& env, int episodes, std::uint64_t seed) {
  EpisodeSummary s;
  for (int e = 0; e < episodes; ++e) {
    toy::Observation obs = env.reset(seed + e);
    agent.begin_episode();
    for (int t = 0; t < env.max_steps(); ++t) {
      const ActResult act = agent.act(obs.frame, obs.path, ActMode::kDeterministic);
      const toy::StepResult r = env.step(act.action);
      s.mean_return += r.reward;
      s.mean_cost += r.cost;
      if (r.terminated || r.truncated) break;
      obs = r.observation;
    }
  }
  s.mean_return /= episodes;
  s.mean_cost /= episodes;
  return s;
}

}  // namespace gin::algos::toy_loop
