#pragma once
/// A GRU forward for inference (no autograd), with the gate arithmetic fused in one loop.
///
/// At batch 1 (10 nodes) the native GRU spends its time in per-operator overhead (about ten
/// small operators per layer and step); here each step is one matrix product plus one loop.
/// Used only when gradients are off, no TorchScript trace is being recorded and the product
/// kernels run (sgemm.h); the results equal torch::nn::GRU's (PyTorch gate order r, z, n) to
/// float rounding. Elsewhere the modules run torch::nn::GRU itself.
#include <torch/nn/modules/rnn.h>
#include <torch/types.h>

namespace gin::modules::detail {

/// One layer's parameters (PyTorch gate order r, z, n): w_ih [3H, In], w_hh [3H, H], b_ih and
/// b_hh [3H]. Also used by the training rollout (gru_rollout.h).
struct GruLayerWeights {
  torch::Tensor w_ih, w_hh, b_ih, b_hh;
};
GruLayerWeights gru_layer_weights(torch::nn::GRUImpl& gru, int64_t layer);

/// Final hidden states [layers, B, H] of a batch-first GRU on x [B, T, In] from h0 = 0.
torch::Tensor gru_final_hidden(torch::nn::GRUImpl& gru, const torch::Tensor& x);

/// One time step through every layer: input [B, In], state [layers, B, H] -> new state
/// [layers, B, H] (the last layer's row is the step's output).
torch::Tensor gru_step(torch::nn::GRUImpl& gru, const torch::Tensor& input,
                       const torch::Tensor& state);

}  // namespace gin::modules::detail
