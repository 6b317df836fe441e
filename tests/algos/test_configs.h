#pragma once
// Small agent configurations shared by the algos tests (sizes that update in milliseconds).
#include <string>

#include "gin/config.h"

namespace gin::algos::testing {

/// sac | wcsac (single-frame state) or gin (social encoder + DAP), tiny networks, H 4, T 4, N 4.
inline gin::Config small_config(const std::string& name) {
  gin::Config c;
  c.seed = 11;
  c.algo.name = gin::config::named<gin::AlgoKind>(name);
  c.algo.batch_size = 32;
  const bool social = c.algo.name == gin::AlgoKind::gin;
  c.model.encoder = social ? gin::EncoderKind::social : gin::EncoderKind::none;
  c.model.head = social ? gin::HeadKind::dap : gin::HeadKind::maxpool;
  c.model.channels = 8;
  c.model.blocks = 1;
  c.model.gru_layers = 1;
  c.model.gru_hidden = 8;
  c.model.fusion_dim = 16;
  c.model.actor_hidden = 32;
  c.model.critic_hidden = 32;
  c.features.history = 4;
  c.features.horizon = 4;
  c.features.nodes = 4;
  c.train.replay_size = 2000;
  return c;
}

/// The MLP agents of the learning tests (single-frame state, max pool, 64-unit networks,
/// batch 64, lr 1e-3 constant, beta starting at softplus(-2)).
inline gin::Config learning_config(const std::string& name, std::uint64_t seed) {
  gin::Config c;
  c.seed = seed;
  c.algo.name = gin::config::named<gin::AlgoKind>(name);
  c.algo.batch_size = 64;
  c.algo.lr = 1e-3;
  c.algo.lr_final = 1e-3;
  c.algo.init_entropy_weight = 0.12692801104297263;  // beta = softplus(-2)
  c.model.encoder = gin::EncoderKind::none;
  c.model.head = gin::HeadKind::maxpool;
  c.model.fusion_dim = 16;
  c.model.actor_hidden = 64;
  c.model.critic_hidden = 64;
  c.train.replay_size = 20000;
  return c;
}

/// The WCSAC of the speed-limit learning test: alpha 0.5, damp 10, the episode limit 10 over
/// the toy's 50 steps of 0.1 s (d from algo.episode_cost_limit).
inline gin::Config speed_limit_config(std::uint64_t seed) {
  gin::Config c = learning_config("wcsac", seed);
  c.algo.cvar_alpha = 0.5;
  c.algo.damp_scale = 10.0;
  c.algo.episode_cost_limit = 10.0;
  c.env.dt = 0.1;
  c.env.max_episode_seconds = 50 * 0.1;
  return c;
}

}  // namespace gin::algos::testing
