// gin-drive: drives the SUMO environment with an exported TorchScript policy (policy.pt).
// It links the environment and the features but not gin::algos or gin::modules: proof that an
// export stands alone.
//
//   gin-drive POLICY.pt --config CONFIG [--episodes N] [--seed S] [--set k=v]...
#include <torch/script.h>
#include <torch/torch.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <deque>
#include <iostream>

#include "envs/navigation_env.h"
#include "gin/config.h"
#include "gin/error.h"
#include "gin/export_format.h"
#include "gin/process.h"
#include "gin/features/path_tracking.h"
#include "gin/features/social_graph.h"
#include "gin/metrics.h"
#include "gin/seed.h"

namespace {

struct DriveArgs {
  std::string policy;
  std::string config;
  std::vector<std::string> overrides;
  int episodes = 10;
  long long seed = -1;
};

/// The observation of the last H frames as the policy's five inputs (batch 1), the mask per
/// frame [1, H, N] as the trained agent reads it (frames before the episode start are padding).
std::vector<torch::jit::IValue> policy_inputs(
    const gin::features::SocialGraphBuilder& builder, const std::deque<gin::Frame>& history,
    const std::array<double, gin::features::kPathFeatureCount>& path, int path_features) {
  const int h = builder.history();
  std::vector<const gin::Frame*> window(h, nullptr);
  const int offset = h - static_cast<int>(history.size());
  for (std::size_t i = 0; i < history.size(); ++i) window[offset + i] = &history[i];
  const gin::features::SocialGraph g = builder.build(gin::features::FrameWindow::of(window, h - 1));
  auto fk = torch::empty({1, path_features});
  for (int i = 0; i < path_features; ++i) fk[0][i] = static_cast<float>(path[i]);
  return {g.nodes.unsqueeze(0), g.adjacency.unsqueeze(0), g.positions.unsqueeze(0),
          g.mask.unsqueeze(0), fk};
}

/// Refuses, in one line naming the file, a policy of another input format than the one built
/// here (files of format 1 took the mask per node, [1, N], and carry no format attribute).
void check_input_format(const torch::jit::Module& policy, const std::string& path) {
  const std::string expected = std::to_string(gin::kExportFormatVersion);
  const std::string redo = "the input format changed (format " + expected +
                           ": motion channels relative to the ego, path features with the "
                           "leader block); re-export it with `gin export`";
  if (!policy.hasattr(gin::kExportFormatAttribute))
    throw gin::DataError(path +
                         ": written by an older gin export (format 1, mask [1, N]) or not "
                         "by gin export; " +
                         redo);
  const c10::IValue version = policy.attr(gin::kExportFormatAttribute);
  if (!version.isInt() || version.toInt() != gin::kExportFormatVersion)
    throw gin::DataError(path + ": input format " +
                         (version.isInt() ? std::to_string(version.toInt()) : "unknown") +
                         ", this gin-drive reads format " + expected + "; " + redo);
}

/// H, the frames of the state window the policy was traced with (1 for SAC and WCSAC); files
/// without the attribute are GIN exports of the configuration's features.history.
int policy_history(const torch::jit::Module& policy, const gin::Config& config) {
  if (!policy.hasattr(gin::kExportHistoryAttribute)) return config.features.history;
  const c10::IValue h = policy.attr(gin::kExportHistoryAttribute);
  if (!h.isInt() || h.toInt() < 1)
    throw gin::DataError(std::string("policy attribute ") + gin::kExportHistoryAttribute +
                         " is not a positive int");
  return static_cast<int>(h.toInt());
}

/// F, the path features the policy reads (attribute of every format-3 file).
int policy_path_features(const torch::jit::Module& policy) {
  const c10::IValue f = policy.attr(gin::kExportPathFeaturesAttribute);
  if (!f.isInt() || f.toInt() < 1 || f.toInt() > gin::features::kPathFeatureCount)
    throw gin::DataError(std::string("policy attribute ") + gin::kExportPathFeaturesAttribute +
                         " is not in [1, " + std::to_string(gin::features::kPathFeatureCount) +
                         "]");
  return static_cast<int>(f.toInt());
}

int drive(const DriveArgs& a) {
  gin::Config config = gin::load_config(a.config, a.overrides);
  if (a.seed >= 0) config.seed = static_cast<std::uint64_t>(a.seed);
  torch::set_num_threads(1);
  torch::jit::Module policy;
  try {
    policy = torch::jit::load(a.policy);
  } catch (const c10::Error& e) {
    throw gin::DataError(
        a.policy + ": not a loadable TorchScript file: " + std::string(e.what_without_backtrace()));
  }
  check_input_format(policy, a.policy);
  policy.eval();
  gin::FeatureOptions state_features = config.features;
  state_features.history = policy_history(policy, config);
  const int path_features = policy_path_features(policy);
  const gin::features::SocialGraphBuilder builder(state_features);
  gin::envs::NavigationEnv env(config.env, config.seed);
  torch::NoGradGuard no_grad;
  std::vector<gin::EpisodeSummary> episodes;
  for (int k = 0; k < a.episodes; ++k) {
    auto obs = env.reset(gin::derive_seed(gin::derive_seed(config.seed, "eval"), k));
    std::deque<gin::Frame> history{obs.frame};
    gin::EpisodeSummary e;
    while (true) {
      torch::Tensor action;
      try {
        action = policy.forward(policy_inputs(builder, history, obs.path_features, path_features))
                     .toTensor();
      } catch (const std::exception& err) {
        std::string why = err.what();
        why = why.substr(0, why.find('\n'));
        throw gin::DataError(a.policy + ": the policy does not accept the inputs of " + a.config +
                             " (features.nodes " + std::to_string(config.features.nodes) +
                             ", history " + std::to_string(builder.history()) + ", hops " +
                             std::to_string(config.features.hops) + "); see spec.json beside it (" +
                             why + ")");
      }
      const auto r = env.step({action[0][0].item<double>(), action[0][1].item<double>()});
      if (gin::envs::add_step(e, r)) break;
      obs = r.observation;
      history.push_back(obs.frame);
      if (static_cast<int>(history.size()) > builder.history()) history.pop_front();
    }
    std::printf("episode %d: return=%.3f cost=%.3f distance=%.1f steps=%d reason=%s\n", k,
                e.episode_return, e.cost, e.distance, e.steps, gin::config::name_of(e.reason));
    episodes.push_back(e);
  }
  std::printf("%s\n", gin::format_metrics_line(gin::aggregate(episodes)).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  gin::prepare_process();
  CLI::App app{"gin-drive: drive SUMO with an exported TorchScript policy", "gin-drive"};
  DriveArgs args;
  app.add_option("POLICY", args.policy, "policy.pt written by gin export")->required();
  app.add_option("--config", args.config,
                 "experiment YAML (env and features must match the export)")
      ->required();
  app.add_option("--set", args.overrides, "override a key: --set section.key=value");
  app.add_option("--episodes", args.episodes, "episodes")->capture_default_str();
  app.add_option("--seed", args.seed, "root seed (default the config's)");
  try {
    app.parse(argc, argv);
    return drive(args);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 64;
  } catch (const gin::UsageError& e) {
    std::cerr << "gin-drive: usage error: " << e.what() << "\n";
    return 64;
  } catch (const gin::Error& e) {
    std::cerr << "gin-drive: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gin-drive: internal error: " << e.what() << "\n";
    return 2;
  }
}
