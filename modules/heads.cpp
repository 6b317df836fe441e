#include "modules/heads.h"

#include "gin/error.h"
#include "modules/detail/matmul.h"

namespace gin::modules {

torch::Tensor dap_weights(const torch::Tensor& positions, double tau) {
  GIN_CHECK(tau > 0.0, "dap_weights: tau must be positive, got " << tau);
  return torch::exp(-positions.norm(2, -1) / tau);
}

FusionDapHeadImpl::FusionDapHeadImpl(const FusionDapHeadOptions& options_) : options(options_) {
  reset();
}

void FusionDapHeadImpl::reset() {
  GIN_CHECK(options.z_dim() > 0 && options.out_dim() > 0,
            "FusionDapHead: z_dim and out_dim must be positive");
  GIN_CHECK(options.tau() > 0.0, "FusionDapHead: tau must be positive, got " << options.tau());
  constexpr int64_t kPosition = 2;  // (x, y) in the ego frame
  fusion =
      register_module("fusion", torch::nn::Linear(options.z_dim() + kPosition, options.out_dim()));
}

torch::Tensor FusionDapHeadImpl::forward(const torch::Tensor& z, const torch::Tensor& positions,
                                         const torch::Tensor& mask) {
  GIN_CHECK(z.dim() == 3 && z.size(2) == options.z_dim(),
            "FusionDapHead: z must be [B, N, " << options.z_dim() << "], got " << z.sizes());
  const int64_t b = z.size(0), n = z.size(1);
  GIN_CHECK(
      positions.dim() == 3 && positions.size(0) == b && positions.size(1) == n &&
          positions.size(2) == 2,
      "FusionDapHead: positions must be [" << b << ", " << n << ", 2], got " << positions.sizes());
  GIN_CHECK(mask.dim() == 2 && mask.size(0) == b && mask.size(1) == n,
            "FusionDapHead: mask must be [" << b << ", " << n << "], got " << mask.sizes());
  const torch::Tensor local =
      torch::relu(detail::linear(torch::cat({z, positions}, 2), fusion->weight, fusion->bias));
  const torch::Tensor valid = mask.to(local.scalar_type());
  const torch::Tensor weights =
      options.distance_weighting() ? valid * dap_weights(positions, options.tau()) : valid;
  // Eq. 7 with the mean over valid nodes: sum_i m_i w_i h_i / max(sum_i m_i, 1).
  const torch::Tensor pooled = torch::bmm(weights.unsqueeze(1), local).squeeze(1);  // [B, F]
  return pooled / valid.sum(1, true).clamp_min(1.0);
}

MaxPoolHeadImpl::MaxPoolHeadImpl(const MaxPoolHeadOptions& options_) : options(options_) {
  reset();
}

void MaxPoolHeadImpl::reset() {
  GIN_CHECK(options.in_features() > 0 && options.out_dim() > 0,
            "MaxPoolHead: in_features and out_dim must be positive");
  GIN_CHECK(options.hidden() >= 0, "MaxPoolHead: hidden must be non-negative");
  if (options.hidden() > 0) {
    hidden =
        register_module("hidden", torch::nn::Linear(2 * options.in_features(), options.hidden()));
    linear = register_module("linear", torch::nn::Linear(options.hidden(), options.out_dim()));
  } else {
    linear = register_module("linear", torch::nn::Linear(options.in_features(), options.out_dim()));
  }
}

torch::Tensor MaxPoolHeadImpl::forward(const torch::Tensor& features, const torch::Tensor& mask) {
  GIN_CHECK(features.dim() == 3 && features.size(2) == options.in_features(),
            "MaxPoolHead: features must be [B, N, " << options.in_features() << "], got "
                                                    << features.sizes());
  GIN_CHECK(mask.dim() == 2 && mask.size(0) == features.size(0) && mask.size(1) == features.size(1),
            "MaxPoolHead: mask must be [B, N] matching features " << features.sizes() << ", got "
                                                                  << mask.sizes());
  torch::Tensor input = features;
  if (options.hidden() > 0) {
    // Each vehicle beside the ego (slot 0): relations such as the closing speed become linear.
    const torch::Tensor ego = features.narrow(1, 0, 1).expand_as(features);
    input =
        torch::relu(detail::linear(torch::cat({features, ego}, 2), hidden->weight, hidden->bias));
  }
  const torch::Tensor local =
      torch::tanh(detail::linear(input, linear->weight, linear->bias));  // in (-1, 1)
  const torch::Tensor valid = mask.to(torch::kBool);
  // Below tanh's range, so an invalid vehicle never wins the max.
  constexpr double kBelowTanh = -2.0;
  const torch::Tensor pooled =
      std::get<0>(local.masked_fill(~valid.unsqueeze(2), kBelowTanh).max(1));
  return pooled * valid.any(1, true).to(pooled.scalar_type());
}

}  // namespace gin::modules
