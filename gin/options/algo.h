#pragma once
/// Options of the `algo` section: SAC / WCSAC / GIN hyper-parameters.
#include <string>
#include <vector>

#include "gin/config_rules.h"

namespace gin {

/// algo.name: SAC (no cost critic), WCSAC (the cost critic on the single-frame state) or GIN
/// (WCSAC on a social context, with the predictor when algo.prediction is on).
enum class AlgoKind { sac, wcsac, gin };

namespace config {
template <>
struct Names<AlgoKind> {
  static constexpr std::array<std::pair<AlgoKind, const char*>, 3> entries{
      {{AlgoKind::sac, "sac"}, {AlgoKind::wcsac, "wcsac"}, {AlgoKind::gin, "gin"}}};
};
}  // namespace config

/// algo.cost_variance: what the cost critic's second head fits. w2: the variance Vc by the
/// paper's 2-Wasserstein loss; second_moment: S = E[C^2] by squared error, Vc = max(S - Qc^2,
/// 1e-8) (unbiased for rare costs; docs/notes/wcsac-constraint.md).
enum class CostVarianceKind { w2, second_moment };

/// algo.kappa_cvar: the actions whose CVaR drives kappa and damp: the replay's (the paper's)
/// or the current policy's, a ~ pi(s) (the multiplier then sees its own effect).
enum class KappaCvarKind { buffer, policy };

/// algo.multiplier: the actor's weight on CVaR. wcsac: max(0, kappa - damp) with kappa learned
/// against d (the paper's rule, clamped); pid: the PID Lagrangian on the episode cost (Stooke,
/// Achiam and Abbeel 2020), kappa and damp unused.
enum class MultiplierKind { wcsac, pid };

namespace config {
template <>
struct Names<CostVarianceKind> {
  static constexpr std::array<std::pair<CostVarianceKind, const char*>, 2> entries{
      {{CostVarianceKind::w2, "w2"}, {CostVarianceKind::second_moment, "second_moment"}}};
};
template <>
struct Names<KappaCvarKind> {
  static constexpr std::array<std::pair<KappaCvarKind, const char*>, 2> entries{
      {{KappaCvarKind::buffer, "buffer"}, {KappaCvarKind::policy, "policy"}}};
};
template <>
struct Names<MultiplierKind> {
  static constexpr std::array<std::pair<MultiplierKind, const char*>, 2> entries{
      {{MultiplierKind::wcsac, "wcsac"}, {MultiplierKind::pid, "pid"}}};
};
}  // namespace config

struct AlgoOptions {
  AlgoKind name = AlgoKind::gin;
  double gamma = 0.99;
  double polyak_tau = 0.005;
  int batch_size = 128;
  double lr = 3e-4;              ///< initial learning rate
  double lr_final = 1e-4;        ///< learning rate after lr_decay_steps
  long lr_decay_steps = 500000;  ///< env steps of linear decay
  double grad_clip = 1.0;        ///< max gradient norm; 0 = off
  double init_entropy_weight =
      0.6931471805599453;            ///< beta at the start (softplus(0), the authors')
  bool cost_constraint = true;       ///< false: plain SAC objective
  double cost_limit = 0.01;          ///< d per step
  double episode_cost_limit = -1.0;  ///< > 0: derive d from an episode limit
  double cvar_alpha = 0.1;           ///< risk level
  double damp_scale = 100.0;
  CostVarianceKind cost_variance = CostVarianceKind::second_moment;
  double kappa_lr = 1.5e-3;  ///< Adam rate of kappa_raw (the GIN authors'), not decayed
  KappaCvarKind kappa_cvar = KappaCvarKind::buffer;
  MultiplierKind multiplier = MultiplierKind::wcsac;
  double pid_kp = 0.05;  ///< PID multiplier gains, per unit of episode cost above the limit
  double pid_ki = 0.005;
  double pid_kd = 0.0;
  long pid_every_steps = 0;  ///< 0: the PID steps at every episode end; N: every N env steps
  bool aux_cost = true;             ///< add the Eq. 8 hazard cost
  long aux_cost_start = 10000;      ///< env step from which the hazard cost is added
  double aux_cost_value = 1.0;      ///< cost of one hazard
  double teacher_forcing = 0.5;     ///< decoder teacher forcing ratio in training
  double prediction_lr = 1e-3;      ///< learning rate of encoder + decoder
  bool rl_grad_to_encoder = false;  ///< let RL gradients reach the encoder
  bool prediction = true;           ///< GIN: train encoder + decoder by the prediction loss
  int prediction_every = 1;         ///< GIN: one prediction step every this many updates
  bool freeze_encoder = false;      ///< GIN: keep a pretrained encoder + decoder fixed

  template <class V>
  void visit(V& v) {
    v("name", name, "algorithm");
    v("gamma", gamma, "discount", config::left_open(0.0, 1.0));
    v("polyak_tau", polyak_tau, "target update rate", config::left_open(0.0, 1.0));
    v("batch_size", batch_size, "samples per update", config::closed(1, 100000));
    v("lr", lr, "initial learning rate", config::positive());
    v("lr_final", lr_final, "learning rate after lr_decay_steps", config::positive());
    v("lr_decay_steps", lr_decay_steps, "env steps of linear decay", config::non_negative());
    v("grad_clip", grad_clip, "max gradient norm, 0 = off", config::non_negative());
    v("init_entropy_weight", init_entropy_weight,
      "entropy weight beta at the start (beta = softplus(raw); raw starts at log(expm1(beta)))",
      config::positive());
    v("cost_constraint", cost_constraint, "constrain the cost (WCSAC); false = SAC objective");
    v("cost_limit", cost_limit, "d: per-step cost limit", config::non_negative());
    v("episode_cost_limit", episode_cost_limit, "> 0: derive d from this episode limit");
    v("cvar_alpha", cvar_alpha, "CVaR risk level alpha", config::open(0.0, 1.0));
    v("damp_scale", damp_scale, "damping of the safety weight", config::non_negative());
    v("cost_variance", cost_variance,
      "cost critic's second head: w2 (variance, W2 loss) or second_moment (E[C^2], squared "
      "error)");
    v("kappa_lr", kappa_lr, "Adam learning rate of kappa (constant)", config::positive());
    v("kappa_cvar", kappa_cvar,
      "actions whose CVaR drives kappa and damp: buffer (replay) or policy (a ~ pi(s))");
    v("multiplier", multiplier,
      "actor's CVaR weight: wcsac (max(0, kappa - damp)) or pid (PID on the episode cost)");
    v("pid_kp", pid_kp, "PID multiplier: proportional gain", config::non_negative());
    v("pid_ki", pid_ki, "PID multiplier: integral gain", config::non_negative());
    v("pid_kd", pid_kd, "PID multiplier: derivative gain", config::non_negative());
    v("pid_every_steps", pid_every_steps,
      "PID multiplier: 0 steps it at every episode end on that episode's cost (Stooke et al.); "
      "N steps it once every N env steps (all environments together) on the mean cost of the "
      "episodes that ended in them (none ended: no step), so that short costly episodes do not "
      "wind the integral up faster per env step than long safe ones unwind it",
      config::non_negative());
    v("aux_cost", aux_cost, "add the Eq. 8 hazard cost from predicted trajectories");
    v("aux_cost_start", aux_cost_start, "env step from which the hazard cost is added",
      config::non_negative());
    v("aux_cost_value", aux_cost_value, "cost of one hazard", config::non_negative());
    v("teacher_forcing", teacher_forcing, "decoder teacher forcing ratio", config::closed(0, 1));
    v("prediction_lr", prediction_lr, "learning rate of encoder + decoder", config::positive());
    v("rl_grad_to_encoder", rl_grad_to_encoder, "let RL gradients reach the encoder");
    v("prediction", prediction,
      "GIN: train encoder + decoder by the prediction loss (false: Table III ablations)");
    v("prediction_every", prediction_every,
      "GIN: one prediction step (encoder + decoder) every this many updates (1: every update, "
      "the paper's); the RL step runs every update",
      config::closed(1, 1000));
    v("freeze_encoder", freeze_encoder,
      "GIN: no prediction updates (a pretrained encoder + decoder stay fixed; hazards still used)");
  }
  std::vector<config::Problem> cross_check() const { return {}; }
};

}  // namespace gin
