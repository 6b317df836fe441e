// constraint_sweep: how a WCSAC multiplier setting behaves on the speed-limit toy (the
// configuration of the WCSAC speed-limit learning test, tests/algos/test_configs.h). Not a
// test: per training seed it prints the training episode cost and the multiplier (kappa, damp,
// the actor's CVaR weight, CVaR of the replay's actions) every 500 env steps, then 20
// deterministic evaluation episodes of seeds training never saw (return, episode cost), and the
// mean over seeds. Figures of docs/notes/wcsac-constraint.md.
//
//   constraint_sweep [--steps N] [--seeds K] [--set algo.key=value ...]
//
// e.g. constraint_sweep --set algo.multiplier=pid --set algo.pid_ki=0.01
#include <torch/torch.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "algos/agent.h"
#include "algos/wcsac.h"
#include "tests/fixtures/toy_envs.h"
#include "gin/config.h"
#include "test_configs.h"
#include "toy_loop.h"

namespace {

using namespace gin::algos;

constexpr std::uint64_t kEvalSeed = 900000;  // as the learning tests
constexpr long kWarmup = 500;
constexpr long kReportEvery = 500;

struct Window {
  double cost = 0.0, episode_return = 0.0;
  int episodes = 0;
  UpdateStats last;
};

/// Trains one seed as toy_loop::train does, printing the window figures.
void train_and_report(Wcsac& agent, toy::Env& env, long steps, std::uint64_t seed) {
  std::uint64_t episode = 0;
  toy::Observation obs = env.reset(seed * 1000 + episode);
  ActingState acting;
  Window w;
  double episode_cost = 0.0, episode_return = 0.0;
  std::printf(
      "  step  ep_return  ep_cost  kappa  damp  cvar_weight  cvar_buffer  qc  eval_return  "
      "eval_cost\n");
  for (long step = 0; step < steps; ++step) {
    const ActMode mode = step < kWarmup ? ActMode::kUniform : ActMode::kSample;
    const ActResult act = agent.act(acting, obs.frame, obs.path, mode);
    const toy::StepResult r = env.step(act.action);
    agent.observe({obs.frame, obs.path, act.action, r.reward, r.cost, act.aux_cost, r.terminated,
                   r.truncated, r.observation.frame, r.observation.path});
    episode_cost += r.cost;
    episode_return += r.reward;
    if (step >= kWarmup) w.last = agent.update();
    if (r.terminated || r.truncated) {
      w.cost += episode_cost;
      w.episode_return += episode_return;
      w.episodes += 1;
      episode_cost = episode_return = 0.0;
      obs = env.reset(seed * 1000 + ++episode);
      acting.reset();
    } else {
      obs = r.observation;
    }
    if ((step + 1) % kReportEvery == 0) {
      const double n = std::max(1, w.episodes);
      // Deterministic evaluation consumes no generator: training goes on as without it.
      toy::SpeedLimitToy eval_env;
      const auto eval = toy_loop::evaluate(agent, eval_env, 20, kEvalSeed);
      std::printf("  %5ld  %6.1f  %6.2f  %7.3f  %8.3f  %7.3f  %7.3f  %7.3f  %6.1f  %6.2f\n",
                  step + 1, w.episode_return / n, w.cost / n, w.last.kappa, w.last.damp,
                  w.last.cvar_weight, w.last.cvar_mean, w.last.qc_mean, eval.mean_return,
                  eval.mean_cost);
      w = Window{};
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  long steps = 4000;
  int seeds = 3;
  std::vector<std::string> overrides;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--steps" && i + 1 < argc) {
      steps = std::atol(argv[++i]);
    } else if (arg == "--seeds" && i + 1 < argc) {
      seeds = std::atoi(argv[++i]);
    } else if (arg == "--set" && i + 1 < argc) {
      overrides.push_back(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: constraint_sweep [--steps N] [--seeds K] [--set k=v ...]\n");
      return 2;
    }
  }
  torch::set_num_threads(1);
  double sum_return = 0.0, sum_cost = 0.0;
  for (int k = 0; k < seeds; ++k) {
    const gin::Config base = gin::algos::testing::speed_limit_config(4 + k);
    const gin::Config config = gin::parse_config(gin::to_yaml(base), "<sweep>", overrides);
    toy::SpeedLimitToy env;
    auto agent = make_agent(config);
    std::printf("seed %d (torch seed %d, training episodes %d)\n", k, 4 + k, 2 + k);
    train_and_report(*agent, env, steps, 2 + k);
    const auto result = toy_loop::evaluate(*agent, env, 20, kEvalSeed);
    std::printf("  eval: return %.1f, episode cost %.2f (limit %.1f)\n", result.mean_return,
                result.mean_cost, config.algo.episode_cost_limit);
    sum_return += result.mean_return;
    sum_cost += result.mean_cost;
  }
  std::printf("mean over %d seeds: return %.1f, episode cost %.2f\n", seeds, sum_return / seeds,
              sum_cost / seeds);
  return 0;
}
