#include "algos/checkpoint_io.h"

#include <map>
#include <utility>
#include <vector>

#include "gin/error.h"

namespace gin::algos {

void write_module(torch::serialize::OutputArchive& archive, const std::string& key,
                  const torch::nn::Module& module) {
  torch::serialize::OutputArchive sub;
  module.save(sub);
  archive.write(key, sub);
}

void load_module_checked(torch::serialize::InputArchive& archive, const std::string& key,
                         torch::nn::Module& module) {
  torch::serialize::InputArchive sub;
  archive.read(key, sub);
  // Module::load replaces each tensor (set_) whatever its shape: compare shapes afterwards and
  // name every tensor whose checkpoint shape differs from the configuration's.
  std::vector<std::pair<std::string, std::vector<int64_t>>> expected;
  for (const auto& p : module.named_parameters())
    expected.emplace_back(p.key(), p.value().sizes().vec());
  for (const auto& b : module.named_buffers())
    expected.emplace_back(b.key(), b.value().sizes().vec());
  module.load(sub);
  std::string mismatches;
  std::map<std::string, torch::Tensor> loaded;
  for (const auto& p : module.named_parameters()) loaded[p.key()] = p.value();
  for (const auto& b : module.named_buffers()) loaded[b.key()] = b.value();
  for (const auto& [name, shape] : expected) {
    const auto got = loaded[name].sizes().vec();
    if (got == shape) continue;
    mismatches += (mismatches.empty() ? "" : "; ") + key + "." + name + ": checkpoint " +
                  c10::str(c10::IntArrayRef(got)) + " vs configuration " +
                  c10::str(c10::IntArrayRef(shape));
  }
  if (!mismatches.empty())
    throw CheckpointError("checkpoint does not match the configuration: " + mismatches);
}

void write_optimizer(torch::serialize::OutputArchive& archive, const std::string& key,
                     const torch::optim::Adam& optimizer) {
  torch::serialize::OutputArchive sub;
  optimizer.save(sub);
  archive.write(key, sub);
}

void read_optimizer(torch::serialize::InputArchive& archive, const std::string& key,
                    torch::optim::Adam& optimizer) {
  torch::serialize::InputArchive sub;
  archive.read(key, sub);
  optimizer.load(sub);
}

void write_scalar(torch::serialize::OutputArchive& archive, const std::string& key, double value) {
  archive.write(key, torch::tensor(value, torch::kFloat64));
}

double read_scalar(torch::serialize::InputArchive& archive, const std::string& key) {
  torch::Tensor t;
  archive.read(key, t);
  return t.item<double>();
}

void read_into(torch::serialize::InputArchive& archive, const std::string& key,
               torch::Tensor& tensor) {
  torch::Tensor v;
  archive.read(key, v);
  torch::NoGradGuard no_grad;
  tensor.copy_(v);
}

void write_generator(torch::serialize::OutputArchive& archive, const std::string& key,
                     const at::Generator& generator) {
  archive.write(key, generator.get_state());
}

void read_generator(torch::serialize::InputArchive& archive, const std::string& key,
                    at::Generator& generator) {
  torch::Tensor state;
  archive.read(key, state);
  generator.set_state(state);
}

void set_learning_rate(torch::optim::Adam& optimizer, double lr) {
  for (auto& group : optimizer.param_groups())
    static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
}

}  // namespace gin::algos
