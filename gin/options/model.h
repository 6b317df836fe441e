#pragma once
/// Options of the `model` section: network sizes and the encoder/head choices.
#include <string>
#include <vector>

#include "gin/config_rules.h"

namespace gin {

/// model.encoder: what turns the window of frames into the head's context. social, vgru and
/// random_noise are torch modules (modules/encoders.h), hmm a Gaussian HMM filtered in Eigen,
/// none the single-frame state of SAC and WCSAC.
enum class EncoderKind { social, vgru, random_noise, hmm, none };
/// model.head: distance-average pooling (the paper's) or max pooling (the "no DAP" ablation).
enum class HeadKind { dap, maxpool };

namespace config {
template <>
struct Names<EncoderKind> {
  static constexpr std::array<std::pair<EncoderKind, const char*>, 5> entries{
      {{EncoderKind::social, "social"},
       {EncoderKind::vgru, "vgru"},
       {EncoderKind::random_noise, "random_noise"},
       {EncoderKind::hmm, "hmm"},
       {EncoderKind::none, "none"}}};
};
template <>
struct Names<HeadKind> {
  static constexpr std::array<std::pair<HeadKind, const char*>, 2> entries{
      {{HeadKind::dap, "dap"}, {HeadKind::maxpool, "maxpool"}}};
};
}  // namespace config

struct ModelOptions {
  EncoderKind encoder = EncoderKind::social;
  HeadKind head = HeadKind::dap;
  int channels = 64;        ///< graph-conv channels
  int blocks = 3;           ///< graph-conv blocks
  int temporal_kernel = 5;  ///< temporal conv kernel (odd)
  int gru_layers = 2;
  int gru_hidden = 64;  ///< Dz
  double decoder_dropout = 0.5;
  int fusion_dim = 256;    ///< H_g size
  int maxpool_hidden = 0;  ///< max-pool head: per-vehicle hidden layer beside the ego (0 = none)
  double dap_tau = 5.0;    ///< m
  int actor_hidden = 256;
  int critic_hidden = 256;
  bool state_dependent_std = false;  ///< actor log std from the state (else a parameter)
  int hmm_states = 3;                ///< hidden states of the Gaussian HMM encoder
  std::string
      pretrained_encoder;  ///< predictor file (gin pretrain) to start encoder + decoder from
  bool scale_inputs =
      false;  ///< fixed per-channel scales on the RL inputs (algos/state_encoders.h)
  bool own_motion = false;  ///< the context encoder also reads each vehicle's own motion

  template <class V>
  void visit(V& v) {
    v("encoder", encoder, "social-context encoder");
    v("head", head, "pooling head");
    v("channels", channels, "graph-conv channels", config::closed(1, 1024));
    v("blocks", blocks, "graph-conv blocks", config::closed(1, 16));
    v("temporal_kernel", temporal_kernel, "temporal conv kernel (odd)", config::closed(1, 31));
    v("gru_layers", gru_layers, "GRU layers of encoder and decoder", config::closed(1, 8));
    v("gru_hidden", gru_hidden, "GRU hidden size = Dz", config::closed(1, 1024));
    v("decoder_dropout", decoder_dropout, "decoder dropout", config::closed(0.0, 0.95));
    v("fusion_dim", fusion_dim, "H_g size", config::closed(1, 4096));
    v("maxpool_hidden", maxpool_hidden,
      "max-pool head: ReLU units of a per-vehicle layer that reads each vehicle's features "
      "beside the ego's before the Linear + tanh and the max; 0 = the reference's single Linear",
      config::closed(0, 4096));
    v("dap_tau", dap_tau, "m: DAP weight scale", config::positive());
    v("actor_hidden", actor_hidden, "actor hidden units", config::closed(1, 4096));
    v("critic_hidden", critic_hidden, "critic hidden units", config::closed(1, 4096));
    v("state_dependent_std", state_dependent_std, "actor log std computed from the state");
    v("hmm_states", hmm_states, "hidden states of the Gaussian HMM", config::closed(1, 32));
    v("pretrained_encoder", pretrained_encoder,
      "predictor file from gin pretrain to initialise encoder + decoder, empty = none");
    v("scale_inputs", scale_inputs,
      "multiply the RL inputs by fixed scales: the single-frame features (x, y by 1/20 m, vx, "
      "vy by 1/10 m/s, ax, ay by 1/5 m/s^2) and F_k's speed (by 1/10 m/s); false = raw units "
      "(the authors')");
    v("own_motion", own_motion,
      "the context encoder (social, vgru) reads each vehicle's own velocity, acceleration and "
      "yaw rate (its relative channels plus the ego's) beside the relative ones: the decoder "
      "predicts positions and needs them; no effect with features.relative_motion false, where "
      "the channels are already each vehicle's own");
  }
  std::vector<config::Problem> cross_check() const {
    std::vector<config::Problem> p;
    if (maxpool_hidden > 0 && head != HeadKind::maxpool)
      p.push_back({"maxpool_hidden", std::string("is for model.head maxpool, the head is '") +
                                         config::name_of(head) + "'"});
    if (temporal_kernel % 2 == 0)
      p.push_back({"temporal_kernel",
                   "must be odd (same padding), got " + std::to_string(temporal_kernel)});
    return p;
  }
};

}  // namespace gin
