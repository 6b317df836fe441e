#pragma once
/// Small helpers for the algorithm's modules (internal to algos/).
#include <memory>
#include <vector>

#include <torch/nn/module.h>
#include <torch/types.h>

namespace gin::algos {

/// A deep copy of `module` whose parameters take no gradient (a polyak target).
template <class M>
M clone_frozen(const M& module) {
  using Impl = typename M::Impl;
  M copy(std::dynamic_pointer_cast<Impl>(module->clone()));
  for (auto& p : copy->parameters()) p.set_requires_grad(false);
  return copy;
}

inline std::vector<torch::Tensor> concat(std::vector<torch::Tensor> a,
                                         const std::vector<torch::Tensor>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace gin::algos
