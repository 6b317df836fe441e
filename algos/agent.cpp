#include "algos/agent.h"

#include <cmath>

#include "algos/hmm_agent.h"
#include "algos/sac.h"
#include "gin/config.h"
#include "gin/error.h"

namespace gin::algos {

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
