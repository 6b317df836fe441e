#pragma once
/// A GRU for training (autograd) whose steps are single graph nodes: one AVX-512 product and
/// one fused gate loop forward, one gate loop and two products backward (gru_gates.h,
/// sgemm.h), instead of the dozen small operators per step of torch's CPU GRU and their
/// backward nodes. The input projections of a layer stay one product over all steps
/// (detail::linear). Results and gradients equal torch::nn::GRU's (gate order r, z, n) to float
/// rounding (tests/modules/kernels_test.cpp).
#include <tuple>
#include <vector>

#include <torch/nn/modules/rnn.h>
#include <torch/types.h>

namespace gin::modules::detail {

/// True when the training GRU may replace gru.forward for x: grad mode on, not tracing, float32
/// CPU, AVX-512 present, and a GRU with biases, one direction and no inter-layer dropout.
bool can_use_training_gru(const torch::nn::GRUImpl& gru, const torch::Tensor& x);

/// gru.forward for a batch-first GRU: x [B, T, In], h0 [layers, B, H] (undefined: zeros) ->
/// {output [B, T, H] of the last layer, h_n [layers, B, H]}, differentiable.
std::tuple<torch::Tensor, torch::Tensor> gru_train_forward(torch::nn::GRUImpl& gru,
                                                           const torch::Tensor& x,
                                                           const torch::Tensor& h0);

/// One step through every layer for step-wise callers (the decoder): input [B, In], states
/// one [B, H] per layer (replaced by the new ones) -> the last layer's new state [B, H].
/// Keeps the layers' states apart, so no per-step stacking or splitting enters the graph.
torch::Tensor gru_train_step(torch::nn::GRUImpl& gru, const torch::Tensor& input,
                             std::vector<torch::Tensor>& states);

}  // namespace gin::modules::detail
