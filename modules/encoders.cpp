#include "modules/encoders.h"

#include <ATen/CPUGeneratorImpl.h>

#include "gin/error.h"
#include "gin/features/social_graph.h"
#include "modules/detail/gru_inference.h"
#include "modules/detail/gru_rollout.h"

namespace gin::modules {

namespace {
void check_nodes(const torch::Tensor& nodes, int64_t channels, const char* who) {
  GIN_CHECK(nodes.dim() == 4, who << ": nodes must be [B, C, H, N], got " << nodes.sizes());
  GIN_CHECK(channels < 0 || nodes.size(1) == channels, who << ": nodes have " << nodes.size(1)
                                                           << " channels, the encoder expects "
                                                           << channels);
}

/// nodes [B, C, H, N] with masked entries zeroed -> node-major channels-last [B, N, H, C].
torch::Tensor masked_node_major(const torch::Tensor& nodes, const torch::Tensor& frames) {
  return (nodes * frames.unsqueeze(1)).permute({0, 3, 2, 1}).contiguous();
}

/// Final hidden states [layers, B, H] of a batch-first GRU over x [B, T, In].
torch::Tensor run_gru(torch::nn::GRU& gru, const torch::Tensor& x) {
  if (!detail::gru_kernel_supports(*gru, x)) return std::get<1>(gru->forward(x));
  if (!torch::GradMode::is_enabled()) return detail::gru_final_hidden(*gru, x);
  return detail::gru_rollout_final_states(*gru, x, torch::Tensor());
}

torch::nn::GRU make_gru(int64_t input, int64_t hidden, int64_t layers) {
  return torch::nn::GRU(torch::nn::GRUOptions(input, hidden).num_layers(layers).batch_first(true));
}
}  // namespace

torch::Tensor frame_mask(const torch::Tensor& mask, int64_t history) {
  const torch::Tensor m = mask.to(torch::kFloat);
  if (m.dim() == 2) return m.unsqueeze(1).expand({m.size(0), history, m.size(1)});
  GIN_CHECK(m.dim() == 3 && m.size(1) == history,
            "mask must be [B, N] or [B, " << history << ", N], got " << mask.sizes());
  return m;
}

torch::Tensor node_mask(const torch::Tensor& mask) {
  const torch::Tensor m = mask.to(torch::kFloat);
  if (m.dim() == 2) return m;
  GIN_CHECK(m.dim() == 3, "mask must be [B, N] or [B, H, N], got " << mask.sizes());
  return std::get<0>(m.max(1));
}

// ---------------------------------------------------------------------------------------------
SocialEncoderImpl::SocialEncoderImpl(const SocialEncoderOptions& options_) : options(options_) {
  reset();
}

void SocialEncoderImpl::reset() {
  GIN_CHECK(options.in_channels() > 0, "SocialEncoder: in_channels must be positive");
  GIN_CHECK(options.blocks() > 0, "SocialEncoder: blocks must be positive");
  blocks = register_module("blocks", torch::nn::ModuleList());
  int64_t channels = options.in_channels();
  for (int64_t i = 0; i < options.blocks(); ++i) {
    blocks->push_back(GraphConvBlock(GraphConvBlockOptions(channels, options.channels())
                                         .hops(options.hops())
                                         .temporal_kernel(options.temporal_kernel())));
    channels = options.channels();
  }
  gru = register_module("gru", make_gru(channels, options.gru_hidden(), options.gru_layers()));
}

EncoderOutput SocialEncoderImpl::forward(const torch::Tensor& nodes, const torch::Tensor& adjacency,
                                         const torch::Tensor& mask) {
  check_nodes(nodes, options.in_channels(), "SocialEncoder");
  const int64_t b = nodes.size(0), h = nodes.size(2), n = nodes.size(3);
  const torch::Tensor frames = frame_mask(mask, h);
  GIN_CHECK(frames.size(0) == b && frames.size(2) == n,
            "SocialEncoder: mask " << mask.sizes() << " does not match nodes " << nodes.sizes());
  // A masked node gathers nothing from and gives nothing to the others: zero its rows (what it
  // sends) in every hop matrix.
  const torch::Tensor adj = adjacency * node_mask(mask).view({b, 1, n, 1});
  torch::Tensor x = masked_node_major(nodes, frames);  // [B, N, H, C], as the GRU wants it
  for (const auto& block : *blocks) x = block->as<GraphConvBlock>()->forward_node_major(x, adj);
  const torch::Tensor hidden = run_gru(gru, x.view({b * n, h, x.size(3)}));
  return {hidden[hidden.size(0) - 1].view({b, n, options.gru_hidden()}), hidden};
}

// ---------------------------------------------------------------------------------------------
VanillaGruEncoderImpl::VanillaGruEncoderImpl(const VanillaGruEncoderOptions& options_)
    : options(options_) {
  reset();
}

void VanillaGruEncoderImpl::reset() {
  GIN_CHECK(options.in_channels() > 0, "VanillaGruEncoder: in_channels must be positive");
  gru = register_module(
      "gru", make_gru(options.in_channels(), options.gru_hidden(), options.gru_layers()));
}

EncoderOutput VanillaGruEncoderImpl::forward(const torch::Tensor& nodes, const torch::Tensor&,
                                             const torch::Tensor& mask) {
  check_nodes(nodes, options.in_channels(), "VanillaGruEncoder");
  const int64_t b = nodes.size(0), c = nodes.size(1), h = nodes.size(2), n = nodes.size(3);
  const torch::Tensor frames = frame_mask(mask, h);
  GIN_CHECK(
      frames.size(0) == b && frames.size(2) == n,
      "VanillaGruEncoder: mask " << mask.sizes() << " does not match nodes " << nodes.sizes());
  const torch::Tensor x = masked_node_major(nodes, frames).view({b * n, h, c});
  const torch::Tensor hidden = run_gru(gru, x);
  return {hidden[hidden.size(0) - 1].view({b, n, options.gru_hidden()}), hidden};
}

// ---------------------------------------------------------------------------------------------
RandomNoiseEncoderImpl::RandomNoiseEncoderImpl(const RandomNoiseEncoderOptions& options_)
    : options(options_) {
  reset();
}

void RandomNoiseEncoderImpl::reset() {
  GIN_CHECK(options.gru_layers() > 0 && options.gru_hidden() > 0,
            "RandomNoiseEncoder: gru_layers and gru_hidden must be positive");
  generator_ = at::make_generator<at::CPUGeneratorImpl>(options.seed());
}

EncoderOutput RandomNoiseEncoderImpl::forward(const torch::Tensor& nodes, const torch::Tensor&,
                                              const torch::Tensor&) {
  check_nodes(nodes, -1, "RandomNoiseEncoder");
  const int64_t b = nodes.size(0), n = nodes.size(3), dz = options.gru_hidden();
  const auto opts = nodes.options().requires_grad(false);
  torch::Tensor z = torch::randn({b, n, dz}, generator_, opts);
  torch::Tensor hidden = torch::randn({options.gru_layers(), b * n, dz}, generator_, opts);
  return {z, hidden};
}

// ---------------------------------------------------------------------------------------------
ContextEncoderOptions context_encoder_options(const gin::ModelOptions& model, int64_t in_channels,
                                              int64_t hops, uint64_t seed) {
  return ContextEncoderOptions()
      .kind(model.encoder)
      .in_channels(in_channels)
      .channels(model.channels)
      .blocks(model.blocks)
      .hops(hops)
      .temporal_kernel(model.temporal_kernel)
      .gru_layers(model.gru_layers)
      .gru_hidden(model.gru_hidden)
      .seed(seed)
      .own_motion(model.own_motion);
}

ContextEncoderImpl::ContextEncoderImpl(const ContextEncoderOptions& options_) : options(options_) {
  reset();
}

void ContextEncoderImpl::reset() {
  social = nullptr;
  vgru = nullptr;
  random_noise = nullptr;
  const EncoderKind kind = options.kind();
  const int64_t inner_channels =
      options.in_channels() + (options.own_motion() ? features::kMotionChannels : 0);
  if (kind == EncoderKind::social) {
    social = register_module("social", SocialEncoder(SocialEncoderOptions(inner_channels)
                                                         .channels(options.channels())
                                                         .blocks(options.blocks())
                                                         .hops(options.hops())
                                                         .temporal_kernel(options.temporal_kernel())
                                                         .gru_layers(options.gru_layers())
                                                         .gru_hidden(options.gru_hidden())));
  } else if (kind == EncoderKind::vgru) {
    vgru = register_module("vgru", VanillaGruEncoder(VanillaGruEncoderOptions(inner_channels)
                                                         .gru_layers(options.gru_layers())
                                                         .gru_hidden(options.gru_hidden())));
  } else if (kind == EncoderKind::random_noise) {
    random_noise =
        register_module("random_noise", RandomNoiseEncoder(RandomNoiseEncoderOptions()
                                                               .gru_layers(options.gru_layers())
                                                               .gru_hidden(options.gru_hidden())
                                                               .seed(options.seed())));
  } else {
    throw gin::Error(std::string("ContextEncoder: encoder kind '") + config::name_of(kind) +
                     "' is not a torch module; expected social, vgru or random_noise");
  }
}

EncoderOutput ContextEncoderImpl::forward(const torch::Tensor& nodes,
                                          const torch::Tensor& adjacency,
                                          const torch::Tensor& mask) {
  if (random_noise) return random_noise->forward(nodes, adjacency, mask);
  check_nodes(nodes, options.in_channels(), "ContextEncoder");
  const torch::Tensor input = options.own_motion() ? features::with_own_motion(nodes) : nodes;
  if (social) return social->forward(input, adjacency, mask);
  return vgru->forward(input, adjacency, mask);
}

}  // namespace gin::modules
