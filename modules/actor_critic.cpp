#include "modules/actor_critic.h"

#include <cmath>

#include "gin/error.h"
#include "modules/detail/matmul.h"

namespace gin::modules {

namespace {
constexpr double kLog2 = 0.69314718055994530942;
constexpr double kHalfLog2Pi = 0.91893853320467274178;

torch::nn::Sequential relu_mlp(int64_t in, int64_t hidden) {
  return torch::nn::Sequential(torch::nn::Linear(in, hidden), torch::nn::ReLU(),
                               torch::nn::Linear(hidden, hidden), torch::nn::ReLU(),
                               torch::nn::Linear(hidden, 1));
}

/// A Sequential of Linear / ReLU / Tanh layers, its products through detail::linear (the
/// product kernel where it runs, torch::linear elsewhere and while tracing).
torch::Tensor mlp_forward(torch::nn::Sequential& mlp, torch::Tensor x) {
  for (const auto& layer : mlp->children()) {
    if (const auto* l = dynamic_cast<torch::nn::LinearImpl*>(layer.get()))
      x = detail::linear(x, l->weight, l->bias);
    else if (dynamic_cast<torch::nn::ReLUImpl*>(layer.get()) != nullptr)
      x = torch::relu(x);
    else if (dynamic_cast<torch::nn::TanhImpl*>(layer.get()) != nullptr)
      x = torch::tanh(x);
    else
      throw gin::Error("mlp_forward: unsupported layer " + layer->name());
  }
  return x;
}

torch::Tensor linear_forward(torch::nn::Linear& l, const torch::Tensor& x) {
  return detail::linear(x, l->weight, l->bias);
}

torch::Tensor state_action(const torch::Tensor& state, const torch::Tensor& action,
                           const CriticOptions& o, const char* who) {
  GIN_CHECK(state.dim() == 2 && state.size(1) == o.state_dim(),
            who << ": state must be [B, " << o.state_dim() << "], got " << state.sizes());
  GIN_CHECK(
      action.dim() == 2 && action.size(0) == state.size(0) && action.size(1) == o.action_dim(),
      who << ": action must be [" << state.size(0) << ", " << o.action_dim() << "], got "
          << action.sizes());
  return torch::cat({state, action}, 1);
}
}  // namespace

torch::Tensor tanh_log_det(const torch::Tensor& u) {
  return 2.0 * (kLog2 - u - torch::softplus(-2.0 * u));
}

torch::Tensor squashed_gaussian_log_prob(const torch::Tensor& u, const torch::Tensor& mean,
                                         const torch::Tensor& log_std) {
  const torch::Tensor z = (u - mean) * torch::exp(-log_std);
  const torch::Tensor gaussian = -0.5 * z * z - log_std - kHalfLog2Pi;
  return (gaussian - tanh_log_det(u)).sum(-1);
}

// ---------------------------------------------------------------------------------------------
SquashedGaussianActorImpl::SquashedGaussianActorImpl(const SquashedGaussianActorOptions& options_)
    : options(options_) {
  reset();
}

void SquashedGaussianActorImpl::reset() {
  const int64_t s = options.state_dim(), a = options.action_dim(), h = options.hidden();
  GIN_CHECK(s > 0 && a > 0 && h > 0, "SquashedGaussianActor: sizes must be positive, got state "
                                         << s << ", action " << a << ", hidden " << h);
  GIN_CHECK(options.log_std_min() < options.log_std_max(),
            "SquashedGaussianActor: log_std_min "
                << options.log_std_min() << " must be below log_std_max " << options.log_std_max());
  trunk =
      register_module("trunk", torch::nn::Sequential(torch::nn::Linear(s, h), torch::nn::Tanh(),
                                                     torch::nn::Linear(h, h), torch::nn::Tanh()));
  mean_head = register_module("mean_head", torch::nn::Linear(h, a));
  log_std_head = nullptr;
  log_std_param = torch::Tensor();
  if (options.state_dependent_std())
    log_std_head = register_module("log_std_head", torch::nn::Linear(h, a));
  else
    log_std_param = register_parameter("log_std", torch::zeros({a}));
}

torch::Tensor SquashedGaussianActorImpl::log_std(const torch::Tensor& hidden_features) {
  const torch::Tensor raw =
      log_std_head ? linear_forward(log_std_head, hidden_features) : log_std_param;
  return raw.clamp(options.log_std_min(), options.log_std_max());
}

ActorOutput SquashedGaussianActorImpl::forward(const torch::Tensor& state, bool deterministic,
                                               c10::optional<at::Generator> generator) {
  GIN_CHECK(state.dim() == 2 && state.size(1) == options.state_dim(),
            "SquashedGaussianActor: state must be [B, " << options.state_dim() << "], got "
                                                        << state.sizes());
  GIN_CHECK(deterministic || generator.has_value(),
            "SquashedGaussianActor: sampling needs a generator");
  const torch::Tensor features = mlp_forward(trunk, state);
  const torch::Tensor mean = linear_forward(mean_head, features);
  const torch::Tensor ls = log_std(features).expand_as(mean);
  torch::Tensor u = mean;
  if (!deterministic) {
    const torch::Tensor noise =
        torch::empty_like(mean, mean.options().requires_grad(false)).normal_(0.0, 1.0, generator);
    u = mean + torch::exp(ls) * noise;  // reparameterised
  }
  return {torch::tanh(u), squashed_gaussian_log_prob(u, mean, ls), mean};
}

torch::Tensor SquashedGaussianActorImpl::act_deterministic(const torch::Tensor& state) {
  GIN_CHECK(state.dim() == 2 && state.size(1) == options.state_dim(),
            "SquashedGaussianActor: state must be [B, " << options.state_dim() << "], got "
                                                        << state.sizes());
  return torch::tanh(linear_forward(mean_head, mlp_forward(trunk, state)));
}

// ---------------------------------------------------------------------------------------------
TwinQImpl::TwinQImpl(const CriticOptions& options_) : options(options_) { reset(); }

void TwinQImpl::reset() {
  GIN_CHECK(options.state_dim() > 0 && options.action_dim() > 0 && options.hidden() > 0,
            "TwinQ: sizes must be positive");
  const int64_t in = options.state_dim() + options.action_dim();
  q1 = register_module("q1", relu_mlp(in, options.hidden()));
  q2 = register_module("q2", relu_mlp(in, options.hidden()));
}

TwinQOutput TwinQImpl::forward(const torch::Tensor& state, const torch::Tensor& action) {
  const torch::Tensor x = state_action(state, action, options, "TwinQ");
  return {mlp_forward(q1, x).squeeze(1), mlp_forward(q2, x).squeeze(1)};
}

// ---------------------------------------------------------------------------------------------
GaussianCostCriticImpl::GaussianCostCriticImpl(const CriticOptions& options_) : options(options_) {
  reset();
}

void GaussianCostCriticImpl::reset() {
  GIN_CHECK(options.state_dim() > 0 && options.action_dim() > 0 && options.hidden() > 0,
            "GaussianCostCritic: sizes must be positive");
  GIN_CHECK(options.variance_floor() > 0.0, "GaussianCostCritic: variance_floor must be positive");
  const int64_t in = options.state_dim() + options.action_dim();
  mean_net = register_module("mean_net", relu_mlp(in, options.hidden()));
  variance_net = register_module("variance_net", relu_mlp(in, options.hidden()));
}

CostCriticOutput GaussianCostCriticImpl::forward(const torch::Tensor& state,
                                                 const torch::Tensor& action) {
  const torch::Tensor x = state_action(state, action, options, "GaussianCostCritic");
  return {mlp_forward(mean_net, x).squeeze(1),
          torch::softplus(mlp_forward(variance_net, x).squeeze(1)) + options.variance_floor()};
}

}  // namespace gin::modules
