#include "algos/agent_networks.h"

#include <cmath>
#include <string>

#include <torch/torch.h>

#include "algos/checkpoint_io.h"
#include "algos/module_util.h"
#include "gin/replay/frame_store.h"

namespace gin::algos {

AgentNetworksImpl::AgentNetworksImpl(const ModelOptions& model, const AlgoOptions& algo,
                                     const NetworkShapes& shapes, gin::modules::ContextEncoder encoder_in,
                                     gin::modules::TrajectoryDecoder decoder_in) {
  if (model.head == HeadKind::maxpool) {
    auto maxpool = gin::modules::MaxPoolHead(gin::modules::MaxPoolHeadOptions()
                                            .in_features(shapes.context_features)
                                            .out_dim(model.fusion_dim)
                                            .hidden(model.maxpool_hidden));
    register_module("maxpool_head", maxpool.ptr());
    head = maxpool.ptr();
  } else {
    auto dap = gin::modules::FusionDapHead(gin::modules::FusionDapHeadOptions()
                                          .z_dim(shapes.context_features)
                                          .out_dim(model.fusion_dim)
                                          .tau(model.dap_tau));
    register_module("dap_head", dap.ptr());
    head = dap.ptr();
  }
  actor = register_module(
      "actor", gin::modules::SquashedGaussianActor(gin::modules::SquashedGaussianActorOptions(shapes.state_dim)
                                                  .action_dim(replay::kActionCount)
                                                  .hidden(model.actor_hidden)
                                                  .state_dependent_std(model.state_dependent_std)));
  q = register_module("q", gin::modules::TwinQ(gin::modules::CriticOptions(shapes.state_dim,
                                                                  replay::kActionCount)
                                               .hidden(model.critic_hidden)));
  q_target = register_module("q_target", clone_frozen(q));
  // softplus^-1(beta) = log(e^beta - 1).
  beta_raw = register_parameter(
      "beta_raw", torch::full({}, std::log(std::expm1(algo.init_entropy_weight)), torch::kFloat32));
  if (encoder_in) encoder = register_module("encoder", encoder_in);
  if (decoder_in) decoder = register_module("decoder", decoder_in);
  if (shapes.cost_critic) {
    cost = register_module(
        "cost", gin::modules::GaussianCostCritic(
                    gin::modules::CriticOptions(shapes.state_dim, replay::kActionCount)
                        .hidden(model.critic_hidden)));
    cost_target = register_module("cost_target", clone_frozen(cost));
    kappa_raw = register_parameter("kappa_raw", torch::zeros({}, torch::kFloat32));
  }
}

std::vector<torch::nn::Module*> AgentNetworksImpl::policy_modules() const {
  std::vector<torch::nn::Module*> out{actor.ptr().get(), &head->module()};
  if (encoder) out.push_back(encoder.ptr().get());
  if (decoder) out.push_back(decoder.ptr().get());
  return out;
}

void AgentNetworksImpl::save_to(torch::serialize::OutputArchive& archive) const {
  for (const auto& child : named_children()) write_module(archive, child.key(), *child.value());
  for (const auto& p : named_parameters(/*recurse=*/false)) archive.write(p.key(), p.value().detach());
}

void AgentNetworksImpl::load_from(torch::serialize::InputArchive& archive) {
  for (const auto& child : named_children())
    load_module_checked(archive, child.key(), *child.value());
  for (auto& p : named_parameters(/*recurse=*/false)) read_into(archive, p.key(), p.value());
}

}  // namespace gin::algos
