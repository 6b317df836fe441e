#include "algos/agent.h"

#include <cmath>

#include "algos/hmm_agent.h"
#include "algos/sac.h"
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

ActResult Agent::act(ActingState& state, const Frame& frame, const replay::PathFeatures& path,
                     ActMode mode) {
  return std::move(act({ActInput{&frame, &path, &state}}, mode).front());
}

std::unique_ptr<Agent> make_agent(const Config& config) {
  AgentOptions o;
  o.algo = config.algo;
  o.features = config.features;
  o.model = config.model;
  o.replay_size = config.train.replay_size;
  o.episode_steps = std::max(1.0, std::round(config.env.max_episode_seconds / config.env.dt));
  o.seed = config.seed;
  const std::string& name = config.algo.name;
  const std::string& encoder = config.model.encoder;
  if (name == "sac" || name == "wcsac") {
    if (encoder != "none")
      throw ConfigError("algo.name " + name + " uses the single-frame state: model.encoder must be "
                        "'none' (got '" + encoder + "'); for an encoder use algo.name gin with "
                        "algo.cost_constraint " + (name == "sac" ? "false" : "true"));
    if (name == "sac") return std::make_unique<Sac>(o);
    return std::make_unique<Wcsac>(o);
  }
  if (name == "gin") {
    if (encoder == "hmm") return std::make_unique<HmmWcsac>(o);  // Table III HMM ablation
    if (encoder == "none")
      throw ConfigError("algo.name gin needs model.encoder social, vgru or random_noise (got '" +
                        encoder + "')");
    return std::make_unique<Gin>(o);
  }
  throw ConfigError("algo.name '" + name + "' is not one of: sac, wcsac, gin");
}

}  // namespace gin::algos
