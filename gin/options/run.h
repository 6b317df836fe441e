#pragma once
/// Options of the `train`, `eval` and `log` sections.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "gin/config_rules.h"

namespace gin {

/// train.warmup_policy: who acts in the warm-up steps.
enum class WarmupPolicy { uniform, rule };
/// log.level.
enum class LogLevel { trace, debug, info, warn, error };

namespace config {
template <>
struct Names<WarmupPolicy> {
  static constexpr std::array<std::pair<WarmupPolicy, const char*>, 2> entries{
      {{WarmupPolicy::uniform, "uniform"}, {WarmupPolicy::rule, "rule"}}};
};
template <>
struct Names<LogLevel> {
  static constexpr std::array<std::pair<LogLevel, const char*>, 5> entries{
      {{LogLevel::trace, "trace"},
       {LogLevel::debug, "debug"},
       {LogLevel::info, "info"},
       {LogLevel::warn, "warn"},
       {LogLevel::error, "error"}}};
};
}  // namespace config

struct TrainOptions {
  long total_steps = 20000;               ///< env steps
  long random_steps = 2000;               ///< warm-up actions first (warmup_policy)
  WarmupPolicy warmup_policy = WarmupPolicy::uniform;  ///< who acts in the warm-up steps
  double warmup_noise = 0.3;              ///< std of the noise on the rule driver's warm-up actions
  long update_after = 1000;               ///< first update once the replay holds more transitions
  double updates_per_step = 1.0;  ///< may be a fraction: 0.5 = one update every second env step
  long replay_size = 50000;       ///< frames kept
  long checkpoint_every = 5000;   ///< env steps
  int threads = 1;                ///< torch intra-op threads
  bool save_replay = true;        ///< store the replay with checkpoints (resume keeps it)
  int envs = 1;                   ///< simulators stepped at once (docs/ARCHITECTURE.md)
  long clone_updates = 0;  ///< behaviour-cloning updates at the end of the warm-up (0 = none)
  double demo_share = 0.0;  ///< share of every update batch drawn from the warm-up's expert steps
  double demo_bc_weight = 0.0;  ///< weight of the actor's cloning term on those samples
  long critic_warmup = 0;   ///< first RL updates that train the critics only

  template <class V>
  void visit(V& v) {
    v("total_steps", total_steps, "env steps of training", config::at_least(1));
    v("random_steps", random_steps,
      "warm-up steps: the first env steps act by train.warmup_policy, not by the policy",
      config::non_negative());
    v("warmup_policy", warmup_policy,
      "who acts in the warm-up steps: uniform (uniform-random actions, the authors') or rule "
      "(the rule driver of gin rollout --policy rule, plus train.warmup_noise), so that the "
      "replay starts with episodes that reach the goal");
    v("warmup_noise", warmup_noise,
      "std of the Gaussian noise added to the rule driver's warm-up actions (then clipped to "
      "[-1, 1]); a function of (seed, step, environment), so resume is exact",
      config::closed(0.0, 2.0));
    v("update_after", update_after,
      "first update once the replay holds more than this many transitions", config::non_negative());
    v("updates_per_step", updates_per_step,
      "updates per env step; a fraction spreads them: env step s runs floor(r s) - "
      "floor(r (s - 1)) updates (0.5: one every second step, e.g. with train.envs 2)",
      config::closed(0, 100));
    v("replay_size", replay_size, "frames kept in the replay", config::at_least(1));
    v("checkpoint_every", checkpoint_every, "env steps between checkpoints", config::at_least(1));
    v("threads", threads, "torch intra-op threads", config::closed(1, 256));
    v("save_replay", save_replay,
      "store the replay with checkpoints, so that --resume and restarts continue with it");
    v("envs", envs,
      "training environments stepped at once, one simulator process each; their observations "
      "are acted on as one batch. Episode e (numbered in the order episodes start) has the "
      "environment seed derive_seed(derive_seed(seed, \"train_episodes\"), e) whichever "
      "environment runs it; a fixed (seed, envs) run is bit-identical from run to run, 1 is "
      "the single-environment loop, and another value trains differently (other batches, "
      "other order)",
      config::closed(1, 64));
    v("clone_updates", clone_updates,
      "behaviour cloning when the warm-up ends (env step train.random_steps): this many "
      "updates of the pooling head and the actor towards the replay's actions (with "
      "warmup_policy rule: the rule driver's; the actor's std towards their spread), before "
      "the first RL update; GIN's predictor learns on every algo.prediction_every-th of these "
      "batches; 0 = none",
      config::non_negative());
    v("demo_share", demo_share,
      "demonstrations mixed into training: with warmup_policy rule the warm-up's steps (the "
      "rule driver's) are also kept in a demonstration store that is never overwritten, and "
      "this share of every update batch is drawn from it (the rest from the replay); 0 = none",
      config::closed(0.0, 0.9));
    v("demo_bc_weight", demo_bc_weight,
      "behaviour regularisation: the actor loss adds w max(1, mean|Q|) mean((mu(s) - a)^2) over the "
      "batch's demonstration samples (train.demo_share), mu the deterministic action, so that "
      "the policy stays near the rule driver where the critic does not pay for leaving it; "
      "0 = none (the paper's actor loss)",
      config::closed(0.0, 100.0));
    v("critic_warmup", critic_warmup,
      "the first this many RL updates train the critics (twin Q, the cost critic) and the "
      "predictor only, on the pooling head's output as the clone left it; the head, the actor, "
      "the entropy weight and the multiplier start after them, so that a behaviour-cloned "
      "actor (train.clone_updates) meets critics that have learnt its values; 0 = none",
      config::non_negative());
  }
  std::vector<config::Problem> cross_check() const {
    std::vector<config::Problem> problems;
    if (demo_share > 0.0 && (warmup_policy != WarmupPolicy::rule || random_steps < 1))
      problems.push_back({"demo_share",
                          "needs demonstrations: train.warmup_policy rule and train.random_steps "
                          "above 0 (the warm-up's steps are the demonstrations)"});
    if (demo_bc_weight > 0.0 && demo_share <= 0.0)
      problems.push_back({"demo_bc_weight",
                          "needs demonstrations in the batches: train.demo_share above 0"});
    if (update_after >= replay_size)
      problems.push_back({"update_after", "must be below train.replay_size (" +
                                              std::to_string(replay_size) +
                                              "): the replay never holds that many transitions"});
    return problems;
  }
};

struct EvalOptions {
  long every_steps = 5000;  ///< env steps between evaluations
  int episodes = 10;        ///< deterministic episodes per evaluation

  template <class V>
  void visit(V& v) {
    v("every_steps", every_steps, "env steps between evaluations", config::at_least(1));
    v("episodes", episodes, "deterministic episodes per evaluation", config::closed(1, 100000));
  }
  std::vector<config::Problem> cross_check() const { return {}; }
};

struct LogOptions {
  LogLevel level = LogLevel::info;
  std::string method;             ///< label for tables and plots; empty = algo.name
  double progress_seconds = 2.0;  ///< s between progress lines

  template <class V>
  void visit(V& v) {
    v("level", level, "log level");
    v("method", method, "label for tables and plots; empty = algo.name");
    v("progress_seconds", progress_seconds, "s between progress lines", config::positive());
  }
  std::vector<config::Problem> cross_check() const { return {}; }
};

}  // namespace gin
