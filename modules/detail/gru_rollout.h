#pragma once
/// Training (autograd) forms of the GRUs on the rollout kernel (gru_rollout_kernel.h): each a
/// single autograd node over every layer and step, forward in blocks of rows that run through
/// all steps, backward through time per block, with the parameter gradients summed per thread
/// in a fixed order. They replace torch's CPU GRU and its backward (about a dozen small
/// operators per layer and step, each a parallel region of its own). Values and gradients equal
/// torch::nn::GRU's (gate order r, z, n) to float rounding (tests/modules/kernels_test.cpp,
/// tests/modules/decoder_heads_test.cpp).
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/rnn.h>
#include <torch/types.h>

namespace gin::modules::detail {

/// True when the GRU kernels serve gru on x: kernels_available(x) (matmul.h) and a batch-first
/// GRU with biases, one direction and no inter-layer dropout. With gradients on the rollout
/// below stands in for gru.forward, without them gru_final_hidden (gru_inference.h).
bool gru_kernel_supports(const torch::nn::GRUImpl& gru, const torch::Tensor& x);

/// The final states h_n [layers, B, H] of gru.forward(x, h0) for x [B, T, In], h0 [layers, B, H]
/// (undefined: zeros); differentiable in x, h0 and every parameter.
torch::Tensor gru_rollout_final_states(torch::nn::GRUImpl& gru, const torch::Tensor& x,
                                       const torch::Tensor& h0);

/// True when the decoder's kernels serve this GRU and output layer for input x:
/// gru_kernel_supports and an output layer with a bias from the GRU's hidden size back to its
/// input size. With gradients on decoder_rollout runs, without them gru_step per step.
bool decoder_kernel_supports(const torch::nn::GRUImpl& gru, const torch::nn::LinearImpl& output,
                             const torch::Tensor& x);

/// The trajectory decoder's rollout (decoder.h): hidden [L, R, H] (the initial states),
/// first_input [R, D], horizon T, teacher [R, T, D] or undefined, use_truth [T, R] (1 where the
/// input after step t is teacher[:, t]; undefined: never), dropout [T, R, H] multipliers or
/// undefined -> displacements [R, T, D], differentiable in hidden, first_input, teacher and
/// every parameter.
torch::Tensor decoder_rollout(torch::nn::GRUImpl& gru, torch::nn::LinearImpl& output,
                              const torch::Tensor& hidden, const torch::Tensor& first_input,
                              int64_t horizon, const torch::Tensor& teacher,
                              const torch::Tensor& use_truth, const torch::Tensor& dropout);

}  // namespace gin::modules::detail
