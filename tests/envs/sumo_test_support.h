#pragma once
// What the SUMO environment tests share: their options, a step's positions as a trace to
// compare episodes by, and an episode driven by the rule driver.
#include <array>
#include <vector>

#include "envs/navigation_env.h"
#include "envs/rule_driver.h"

namespace gin_test {

/// The default environment options with `npcs` random NPCs (0: a quiet map for staged scenes).
inline gin::EnvOptions options_with_npcs(int npcs) {
  gin::EnvOptions o;
  o.npc_count = npcs;
  return o;
}

/// Appends the ego's and every observed vehicle's position and the step's reward to `trace`:
/// two episodes are the same when their traces are equal.
inline void append_positions(std::vector<double>& trace, const gin::envs::StepResult& r) {
  trace.push_back(r.observation.frame.ego.x);
  trace.push_back(r.observation.frame.ego.y);
  for (const auto& a : r.observation.frame.agents) {
    trace.push_back(a.x);
    trace.push_back(a.y);
  }
  trace.push_back(r.reward);
}

/// Steps `env` with the same `action` until the episode ends or `max_steps` steps were taken;
/// returns the last step.
inline gin::envs::StepResult hold_action(gin::envs::NavigationEnv& env,
                                         const std::array<double, 2>& action, int max_steps) {
  gin::envs::StepResult r;
  for (int k = 0; k < max_steps; ++k) {
    r = env.step(action);
    if (r.terminated || r.truncated) break;
  }
  return r;
}

/// How an episode driven by the rule driver went: its last step and the steps taken.
struct DrivenEpisode {
  gin::envs::StepResult last;
  int steps = 0;
};

/// Steps `env` with `driver`'s actions from `obs` until the episode ends or `max_steps` steps
/// were taken.
inline DrivenEpisode drive_rule_driver(gin::envs::NavigationEnv& env, gin::envs::RuleDriver& driver,
                                       gin::envs::Observation obs, int max_steps) {
  DrivenEpisode e;
  while (e.steps < max_steps) {
    e.last = env.step(driver.act(obs, env.route()));
    obs = e.last.observation;
    ++e.steps;
    if (e.last.terminated || e.last.truncated) break;
  }
  return e;
}

}  // namespace gin_test
