#pragma once
/// The trajectory decoder's training rollout as one autograd node: all T steps of every GRU
/// layer, the tanh, dropout, output layer, skip connection and teacher forcing
/// (decoder_kernel.h), forward in blocks of rows that run through every step, backward through
/// time per block. It replaces about twenty small operators and their backward nodes per step
/// (each a parallel region of its own). Values and gradients equal the step-wise decoder's to
/// float rounding (tests/modules/decoder_heads_test.cpp).
#include <torch/nn/modules/linear.h>
#include <torch/nn/modules/rnn.h>
#include <torch/types.h>

namespace gin::modules::detail {

/// True when decoder_rollout may serve this GRU and output layer for input x: the training
/// GRU's conditions (gru_train.h) and an output layer with a bias from the GRU's hidden size
/// back to its input size.
bool can_use_training_decoder(const torch::nn::GRUImpl& gru, const torch::nn::LinearImpl& output,
                              const torch::Tensor& x);

/// hidden [L, R, H] (the initial states), first_input [R, D], horizon T, teacher [R, T, D] or
/// undefined, use_truth [T, R] (1 where the input after step t is teacher[:, t]; undefined:
/// never), dropout [T, R, H] multipliers or undefined -> displacements [R, T, D],
/// differentiable in hidden, first_input, teacher and every parameter.
torch::Tensor decoder_rollout(torch::nn::GRUImpl& gru, torch::nn::LinearImpl& output,
                              const torch::Tensor& hidden, const torch::Tensor& first_input,
                              int64_t horizon, const torch::Tensor& teacher,
                              const torch::Tensor& use_truth, const torch::Tensor& dropout);

}  // namespace gin::modules::detail
