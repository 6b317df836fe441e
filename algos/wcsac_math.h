#pragma once
/// Numeric helpers of SAC / WCSAC (paper Eq. 2-3; docs/ARCHITECTURE.md lists the equations). Each has a unit test against a
/// hand-computed value in tests/algos/wcsac_math_test.cpp.
#include <vector>

#include <torch/types.h>

namespace torch::nn {
class Module;
}

namespace gin::algos {

/// phi(Phi^-1(alpha)) / alpha: the CVaR multiplier of a Gaussian at risk level alpha in (0, 1).
/// (The paper prints phi(Phi(alpha)); Phi^-1 is meant.) alpha 0.1 -> 1.7550, alpha 0.5 -> 0.7979.
double cvar_multiplier(double alpha);

/// Phi^-1(p): inverse CDF of the standard normal, p in (0, 1), to ~1e-12.
double normal_quantile(double p);

/// CVaR_alpha = Qc + cvar_multiplier(alpha) * sqrt(Vc) (Eq. 2 with the Gaussian cost critic).
/// qc, vc [B] -> [B]. The agent's CVaR of the buffer actions and of the policy's actions.
torch::Tensor cvar(const torch::Tensor& qc, const torch::Tensor& vc, double alpha);

/// Soft Bellman target of the twin Q critics:
/// r + gamma (1 - terminated) (min(Q1', Q2') - beta log pi(a'|s')). `terminated` is the true
/// end of the episode (1 = no bootstrap); a time-limit truncation is 0 here and bootstraps.
/// All [B] (any equal shapes); beta a scalar tensor.
torch::Tensor soft_q_target(const torch::Tensor& reward, const torch::Tensor& terminated,
                            double gamma, const torch::Tensor& q1_next,
                            const torch::Tensor& q2_next, const torch::Tensor& log_prob_next,
                            const torch::Tensor& beta);

/// Target of the cost mean: c + gamma (1 - done) Qc'(s', a'). All [B] (any equal shapes).
torch::Tensor cost_mean_target(const torch::Tensor& cost, const torch::Tensor& qc_next,
                               const torch::Tensor& done, double gamma);

/// Target of the cost variance, with the done mask both reference codes forget:
/// c^2 + (1 - done) (2 gamma c Qc' + gamma^2 Vc' + gamma^2 Qc'^2) - Qc^2, clipped to
/// [1e-8, 1e8]. `qc` is the current critic's Qc(s, a) (detached by the caller). All [B] (any equal shapes).
torch::Tensor cost_variance_target(const torch::Tensor& cost, const torch::Tensor& qc,
                                   const torch::Tensor& qc_next, const torch::Tensor& vc_next,
                                   const torch::Tensor& done, double gamma);

/// Target of the cost second moment S = E[C^2] (the second_moment form of the cost critic):
/// c^2 + gamma (1 - done) (2 c Qc' + gamma S'). Squared error against it is unbiased for the
/// variance of a rare cost, where the W2 fit of sqrt(Vc) is not (shared/REFERENCE.md, WCSAC).
/// All [B] (any equal shapes).
torch::Tensor cost_second_moment_target(const torch::Tensor& cost, const torch::Tensor& qc_next,
                                        const torch::Tensor& s_next, const torch::Tensor& done,
                                        double gamma);

/// The variance of the second_moment form: Vc = max(S - Qc^2, 1e-8). s, qc [B] -> [B]; the
/// gradient reaches both while S - Qc^2 is above the floor.
torch::Tensor variance_from_second_moment(const torch::Tensor& s, const torch::Tensor& qc);

/// The variance part of the 2-Wasserstein distance between N(., vc) and N(., vt):
/// 0.5 mean(vc + vt - 2 sqrt(vc vt)). vc, vt [B] -> scalar.
torch::Tensor w2_variance_loss(const torch::Tensor& vc, const torch::Tensor& vt);

/// Loss of the safety weight: mean(kappa * (d - CVaR)), CVaR detached. Descending it raises
/// kappa while CVaR > d and lowers it while CVaR < d. kappa scalar, cvar [B] -> scalar.
torch::Tensor kappa_loss(const torch::Tensor& kappa, double cost_limit, const torch::Tensor& cvar);

/// The damp term of the WCSAC actor loss: damp_scale * mean(d - CVaR(s, a_buffer)). Negative
/// while the constraint is violated (CVaR above d), so that the actor's weight on CVaR,
/// kappa - damp, rises above kappa; positive (a smaller weight) while there is slack.
double damp_term(double damp_scale, double cost_limit, const torch::Tensor& cvar_buffer);

/// The actor's weight on CVaR: max(0, kappa - damp). Clamped at zero: with slack and a large
/// damp_scale, kappa - damp turns negative and would pay the actor to seek cost.
double actor_cvar_weight(double kappa, double damp);

/// The cost term of the WCSAC actor loss (Eq. 3): mean(actor_cvar_weight(kappa, damp) *
/// CVaR(s, pi(s))). kappa and damp are constants of this step (no gradient reaches kappa);
/// cvar_policy [B].
torch::Tensor actor_cost_loss(double kappa, double damp, const torch::Tensor& cvar_policy);

/// Gains of the PID Lagrangian multiplier (Stooke, Achiam and Abbeel 2020, Alg. 2).
struct PidGains {
  double kp = 0.0, ki = 0.0, kd = 0.0;
};

/// The PID multiplier's memory: the integral of the error and the previous episode cost.
struct PidState {
  double integral = 0.0;       ///< I, clamped at >= 0
  double previous_cost = 0.0;  ///< J_prev (0 before the first episode, as in the paper)
  double multiplier = 0.0;     ///< lambda of the last step
};

/// One step of the PID Lagrangian on an episode cost J against the episode limit L:
///   e = J - L;  D = max(0, J - J_prev);  I = max(0, I + e);  lambda = max(0, kp e + ki I + kd D).
PidState pid_multiplier_step(const PidState& state, double episode_cost, double episode_limit,
                             const PidGains& gains);

/// Per-step cost limit equivalent to an episode limit over `horizon` steps:
/// d = limit (1 - gamma^T) / ((1 - gamma) T).
double per_step_cost_limit(double episode_limit, double gamma, long horizon);

/// target <- (1 - tau) target + tau source, parameter by parameter (and buffers copied), under
/// NoGradGuard. Both modules must have the same structure (target made by clone()).
void polyak_update(torch::nn::Module& target, const torch::nn::Module& source, double tau);

/// Total gradient norm of the parameters that have a gradient, then (max_norm > 0) scales the
/// gradients so that the norm is at most max_norm. Call after backward(), before step().
/// Returns the norm before clipping.
double clip_gradients(const std::vector<torch::Tensor>& parameters, double max_norm);

/// Linear decay from lr0 at step 0 to lr1 at decay_steps, constant after; decay_steps 0 -> lr0.
double linear_lr(long step, double lr0, double lr1, long decay_steps);

}  // namespace gin::algos
