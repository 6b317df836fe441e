#include "algos/hmm_agent.h"

#include "gin/error.h"
#include "gin/io/atomic_file.h"

namespace gin::algos {
namespace {

GaussianHmm read_hmm(const AgentOptions& o) {
  const std::string& path = o.model.pretrained_encoder;
  if (path.empty())
    throw ConfigError("model.encoder hmm needs model.pretrained_encoder: the hmm.txt of a "
                      "gin pretrain run with model.encoder hmm");
  std::string text;
  try {
    text = io::read_file(path);
  } catch (const Error& e) {
    throw DataError(path + ": cannot read the HMM (" + e.what() + ")");
  }
  GaussianHmm hmm = GaussianHmm::from_text(text, path);
  if (hmm.states() != o.model.hmm_states || hmm.dim() != kHmmObservationDim)
    throw ConfigError(path + ": an HMM of " + std::to_string(hmm.states()) + " states and " +
                      std::to_string(hmm.dim()) + " dimensions; model.hmm_states is " +
                      std::to_string(o.model.hmm_states));
  return hmm;
}

}  // namespace

HmmWcsac::HmmWcsac(const AgentOptions& options)
    : Wcsac(options, options.features.history, 0), hmm_(read_hmm(options)) {
  build(hmm_.states());
  build_cost();
  finish_build();
}

NodeContext HmmWcsac::contexts(const std::vector<features::FrameWindow>& windows, bool grad) {
  const auto graph = state_graph_->build_batch(windows);
  NodeContext c;
  c.features = hmm_context(hmm_, graph);  // [B, N, K], no gradient (a fixed model)
  c.positions = graph.positions;
  c.mask = graph.valid;
  return c;
}

}  // namespace gin::algos
