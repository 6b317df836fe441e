#pragma once
/// The HMM ablation of the paper's Table III as an agent: WCSAC with the DAP head on top of the
/// Gaussian HMM social context (algos/hmm.h) instead of a learned encoder. The HMM is fitted
/// offline (`gin pretrain` with model.encoder hmm) and fixed; model.pretrained_encoder names
/// its file (RUN/checkpoints/hmm.txt). Z of a node = its filtered state posterior [K].
/// make_agent builds it for algo.name gin with model.encoder hmm. No prediction, no hazard cost.
#include <string>
#include <vector>

#include "algos/hmm.h"
#include "algos/sac.h"

namespace gin::algos {

class HmmWcsac : public Wcsac {
 public:
  /// Reads the HMM from options.model.pretrained_encoder (ConfigError when empty, DataError
  /// when unreadable, ConfigError when its state count differs from model.hmm_states).
  explicit HmmWcsac(const AgentOptions& options);
  std::string name() const override { return "gin-hmm"; }
  const GaussianHmm& hmm() const { return hmm_; }

 protected:
  NodeContext contexts(const std::vector<features::FrameWindow>& windows, bool grad) override;

 private:
  GaussianHmm hmm_;
};

}  // namespace gin::algos
