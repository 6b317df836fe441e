#include "algos/agent.h"

#include <cmath>

#include "algos/wcsac.h"
#include "gin/config.h"
#include "gin/error.h"

namespace gin::algos {

std::vector<const Frame*> ActingState::push(const Frame& frame, int keep) {
  GIN_CHECK(keep >= 1, "ActingState::push: an acting window of at least one frame");
  frames_.push_back(frame);
  while (static_cast<int>(frames_.size()) > keep) frames_.pop_front();
  std::vector<const Frame*> window(keep, nullptr);
  const int offset = keep - static_cast<int>(frames_.size());
  for (std::size_t i = 0; i < frames_.size(); ++i) window[offset + i] = &frames_[i];
  return window;
}

std::unique_ptr<Wcsac> make_agent(const Config& config) {
  AgentOptions o;
  o.algo = config.algo;
  o.features = config.features;
  o.model = config.model;
  o.replay_size = config.train.replay_size;
  o.demo_share = config.train.demo_share;
  o.demo_bc_weight = config.train.demo_bc_weight;
  // A record per step and one per episode's last observation; twice the steps is room for
  // interleaved environments too.
  o.demo_capacity = 2 * config.train.random_steps + 2;
  o.critic_warmup = config.train.critic_warmup;
  o.episode_steps = std::max(1.0, std::round(config.env.max_episode_seconds / config.env.dt));
  o.seed = config.seed;
  return std::make_unique<Wcsac>(o);
}

}  // namespace gin::algos
