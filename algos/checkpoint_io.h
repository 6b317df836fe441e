#pragma once
/// Reading and writing the pieces of an agent checkpoint (agent.pt): modules, optimisers,
/// scalars, tensors and generator states under named keys. Shared by the algorithm and its
/// components (algos/wcsac.cpp, cost_critic.cpp, online_predictor.cpp, state_encoders.cpp).
#include <string>

#include <ATen/core/Generator.h>
#include <torch/nn/module.h>
#include <torch/optim/adam.h>
#include <torch/serialize/archive.h>

namespace gin::algos {

void write_module(torch::serialize::OutputArchive& archive, const std::string& key,
                  const torch::nn::Module& module);
/// Reads the sub-archive `key` into `module`; throws CheckpointError naming every tensor whose
/// shape in the checkpoint differs from the module's (Module::load alone would silently resize).
void load_module_checked(torch::serialize::InputArchive& archive, const std::string& key,
                         torch::nn::Module& module);
void write_optimizer(torch::serialize::OutputArchive& archive, const std::string& key,
                     const torch::optim::Adam& optimizer);
void read_optimizer(torch::serialize::InputArchive& archive, const std::string& key,
                    torch::optim::Adam& optimizer);
void write_scalar(torch::serialize::OutputArchive& archive, const std::string& key, double value);
double read_scalar(torch::serialize::InputArchive& archive, const std::string& key);
/// Copies the tensor `key` into `tensor` (same shape; keeps requires_grad and identity).
void read_into(torch::serialize::InputArchive& archive, const std::string& key,
               torch::Tensor& tensor);
void write_generator(torch::serialize::OutputArchive& archive, const std::string& key,
                     const at::Generator& generator);
void read_generator(torch::serialize::InputArchive& archive, const std::string& key,
                    at::Generator& generator);
/// Sets the learning rate of every parameter group.
void set_learning_rate(torch::optim::Adam& optimizer, double lr);

}  // namespace gin::algos
