#include "algos/state_encoders.h"

#include <c10/util/Optional.h>
#include <torch/torch.h>

#include "algos/checkpoint_io.h"

namespace gin::algos {
namespace {

using torch::indexing::Slice;

/// Channels 0..8 of the single-frame graph (x, y, cos, sin, vx, vy, ax, ay, yaw rate).
constexpr int64_t kSingleFrameFeatures = 9;

class SingleFrameEncoder : public StateEncoder {
 public:
  explicit SingleFrameEncoder(bool scale_inputs) {
    if (scale_inputs)
      scales_ = torch::tensor(at::ArrayRef<float>(kSingleFrameScales, kSingleFrameFeatures));
  }
  int history() const override { return 1; }
  int64_t context_features() const override { return kSingleFrameFeatures; }
  NodeContext encode(const features::SocialGraphBatch& graph, bool) override {
    // nodes [B, C, 1, N] -> the 9 features of each vehicle [B, N, 9].
    NodeContext c;
    c.features = graph.nodes.index({Slice(), Slice(0, kSingleFrameFeatures), 0})
                     .permute({0, 2, 1})
                     .contiguous();
    if (scales_.defined()) c.features = c.features * scales_;
    c.positions = graph.positions;
    c.mask = graph.valid;
    return c;
  }

 private:
  torch::Tensor scales_;  ///< [9], undefined = raw features
};

class ContextStateEncoder : public StateEncoder {
 public:
  ContextStateEncoder(modules::ContextEncoder encoder, int history, bool rl_grad)
      : encoder_(std::move(encoder)), history_(history), rl_grad_(rl_grad) {}
  int history() const override { return history_; }
  int64_t context_features() const override { return encoder_->output_dim(); }
  NodeContext encode(const features::SocialGraphBatch& graph, bool grad) override {
    const bool through = grad && rl_grad_;
    c10::optional<torch::NoGradGuard> no_grad;
    if (!through) no_grad.emplace();
    const modules::EncoderOutput out = encoder_->forward(graph.nodes, graph.adjacency, graph.mask);
    NodeContext c;
    c.features = through ? out.z : out.z.detach();
    c.positions = graph.positions;
    c.mask = graph.valid;
    c.hidden = out.hidden;
    return c;
  }
  std::vector<torch::Tensor> critic_parameters() const override {
    return rl_grad_ ? encoder_->parameters() : std::vector<torch::Tensor>{};
  }
  bool social_context() const override { return true; }
  void save(torch::serialize::OutputArchive& archive) const override {
    if (encoder_->random_noise)
      write_generator(
          archive, "noise_generator",
          const_cast<modules::RandomNoiseEncoderImpl&>(*encoder_->random_noise).generator());
  }
  void load(torch::serialize::InputArchive& archive) override {
    if (encoder_->random_noise)
      read_generator(archive, "noise_generator", encoder_->random_noise->generator());
  }

 private:
  modules::ContextEncoder encoder_;
  int history_;
  bool rl_grad_;
};

class HmmStateEncoder : public StateEncoder {
 public:
  HmmStateEncoder(GaussianHmm hmm, int history) : hmm_(std::move(hmm)), history_(history) {}
  int history() const override { return history_; }
  int64_t context_features() const override { return hmm_.states(); }
  NodeContext encode(const features::SocialGraphBatch& graph, bool) override {
    NodeContext c;
    c.features = hmm_context(hmm_, graph);  // [B, N, K], no gradient (a fixed model)
    c.positions = graph.positions;
    c.mask = graph.valid;
    return c;
  }

 private:
  GaussianHmm hmm_;
  int history_;
};

}  // namespace

NodeContext NodeContext::rows(int64_t from, int64_t count) const {
  NodeContext c{features.narrow(0, from, count),
                positions.narrow(0, from, count),
                mask.narrow(0, from, count),
                {}};
  if (hidden.defined()) {
    const int64_t n = features.size(1);
    c.hidden = hidden.narrow(1, from * n, count * n);
  }
  return c;
}

std::unique_ptr<StateEncoder> single_frame_encoder(bool scale_inputs) {
  return std::make_unique<SingleFrameEncoder>(scale_inputs);
}

std::unique_ptr<StateEncoder> context_state_encoder(modules::ContextEncoder encoder, int history,
                                                    bool rl_grad_to_encoder) {
  return std::make_unique<ContextStateEncoder>(std::move(encoder), history, rl_grad_to_encoder);
}

std::unique_ptr<StateEncoder> hmm_state_encoder(GaussianHmm hmm, int history) {
  return std::make_unique<HmmStateEncoder>(std::move(hmm), history);
}

}  // namespace gin::algos
