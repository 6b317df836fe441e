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

}  // namespace gin::algos::testing
