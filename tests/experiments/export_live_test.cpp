// The exported files against the live trained agent: a small GIN agent trained on the toy traffic,
// saved, exported through the path `gin export` takes (experiments/export_checkpoint.h), and
// policy.pt / predictor.pt compared with act() (its action and ActResult::prediction) of the agent that trained.
#include <gtest/gtest.h>
#include <torch/script.h>
#include <torch/torch.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "algos/agent.h"
#include "algos/predictor_training.h"
#include "algos/wcsac.h"
#include "tests/fixtures/toy_envs.h"
#include "experiments/export_checkpoint.h"
#include "gin/config.h"
#include "gin/export_format.h"
#include "gin/features/social_graph.h"
#include "tests/algos/test_configs.h"
#include "tests/algos/toy_loop.h"
#include "tests/experiments/gin_process.h"

namespace fs = std::filesystem;
namespace ga = gin::algos;
namespace gf = gin::features;

namespace {

/// Largest |policy.pt - agent| accepted (the agent runs the product kernels where the processor
/// has them, the files the traced torch operators).
constexpr double kTolerance = 1e-5;
constexpr long kTrainSteps = 300;
constexpr long kRandomSteps = 100;
constexpr int kEpisodes = 3;
constexpr int kStepsPerEpisode = 60;

/// A composition the test exports: the algos tests' small configuration of `algo`, with `encoder`
/// and `head` where given.
struct Composition {
  std::string label, algo, encoder, head;
  int maxpool_hidden = 0;
};

// Test names show the label, not the bytes.
void PrintTo(const Composition& k, std::ostream* os) { *os << k.label; }

/// The small configuration with a longer window and a slot for every vehicle of the toy within
/// the sensor range, so vehicles enter and leave the graph mid-window.
gin::Config live_config(const Composition& k) {
  gin::Config c = gin::algos::testing::small_config(k.algo);
  if (!k.encoder.empty()) c.model.encoder = gin::config::named<gin::EncoderKind>(k.encoder);
  if (!k.head.empty()) c.model.head = gin::config::named<gin::HeadKind>(k.head);
  c.model.maxpool_hidden = k.maxpool_hidden;
  c.features.history = 8;
  c.features.horizon = 4;
  c.features.nodes = 12;
  return c;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("gin_export_live_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// Every parameter the exported files hold, by module and name, copied.
std::map<std::string, torch::Tensor> policy_parameters(ga::Wcsac& agent) {
  std::map<std::string, torch::Tensor> out;
  int i = 0;
  for (const torch::nn::Module* m : agent.networks->policy_modules()) {
    const std::string module = std::to_string(i++) + "." + m->name();
    for (const auto& p : m->named_parameters())
      out[module + "." + p.key()] = p.value().detach().clone();
  }
  return out;
}

/// What a deployment sees at one step: the last H frames, padded at the front with null frames,
/// as ActingState::push (algos/agent.h) and gin-drive keep it.
std::vector<const gin::Frame*> acting_window(const std::deque<gin::Frame>& history, int h) {
  std::vector<const gin::Frame*> window(h, nullptr);
  const int offset = h - static_cast<int>(history.size());
  for (std::size_t i = 0; i < history.size(); ++i) window[offset + i] = &history[i];
  return window;
}

/// Runs gin-drive with `args`; stdout and stderr together.
gin_test::Result run_drive(const std::string& args) {
  return gin_test::run_command(std::string(GIN_DRIVE_EXECUTABLE) + " " + args);
}

bool has_id(const gin::Frame& f, int64_t id) {
  return std::any_of(f.agents.begin(), f.agents.end(),
                     [id](const gin::AgentState& a) { return a.id == id; });
}

}  // namespace

class ExportLiveComposition : public ::testing::TestWithParam<Composition> {};

// Every composition that exports: GIN (social + DAP, the default), its V-GRU and max-pool
// variants, and the single-frame SAC and WCSAC policies (H = 1, no predictor), SAC also with the
// max-pool head's per-vehicle hidden layer (model.maxpool_hidden).
INSTANTIATE_TEST_SUITE_P(
    Compositions, ExportLiveComposition,
    ::testing::Values(Composition{"gin", "gin", "", ""},
                      Composition{"gin_vgru_maxpool", "gin", "vgru", "maxpool"},
                      Composition{"sac", "sac", "", ""}, Composition{"wcsac", "wcsac", "", ""},
                      Composition{"sac_maxpool_hidden", "sac", "", "", 16}),
    [](const ::testing::TestParamInfo<Composition>& info) { return info.param.label; });

TEST_P(ExportLiveComposition, FilesMatchTheTrainedAgentOnToyEpisodes) {
  const gin::Config config = live_config(GetParam());
  auto agent = ga::make_agent(config);
  auto* gin_agent = agent.get();
  ASSERT_NE(gin_agent, nullptr);
  const bool with_predictor = gin_agent->has_predictor();
  const auto initial = policy_parameters(*gin_agent);
  ga::toy::InteractingTrafficToy env;
  ga::toy_loop::train(*agent, env, {kTrainSteps, kRandomSteps, kRandomSteps}, 3);
  // A parameter still at its initial value would hide a file that holds initial parameters.
  for (const auto& [name, value] : policy_parameters(*gin_agent))
    EXPECT_GT((value - initial.at(name)).abs().max().item<double>(), 0.0)
        << name << " did not move in training";

  const fs::path root = fresh_dir("files_" + GetParam().label);
  const fs::path checkpoint = root / "checkpoint", out = root / "export";
  fs::create_directories(checkpoint);
  agent->save(checkpoint.string(), /*with_replay=*/false);
  const auto report =
      gin::experiments::export_checkpoint(config, checkpoint.string(), out.string());
  gin::experiments::check_export_report(report);
  torch::jit::Module policy = torch::jit::load(report.policy_path);
  ASSERT_EQ(report.predictor_path.empty(), !with_predictor);
  torch::jit::Module predictor;
  if (with_predictor) predictor = torch::jit::load(report.predictor_path);
  ASSERT_TRUE(policy.hasattr(gin::kExportFormatAttribute));
  EXPECT_EQ(policy.attr(gin::kExportFormatAttribute).toInt(), gin::kExportFormatVersion);
  // H as the agent reads it: 8 frames for GIN, 1 for the single-frame state of SAC and WCSAC.
  const int h = gin_agent->history();
  EXPECT_EQ(h, config.algo.name == gin::AlgoKind::gin ? config.features.history : 1);
  ASSERT_TRUE(policy.hasattr(gin::kExportHistoryAttribute));
  EXPECT_EQ(policy.attr(gin::kExportHistoryAttribute).toInt(), h);

  gin::FeatureOptions state_features = config.features;
  state_features.history = h;
  const gf::SocialGraphBuilder builder(state_features);
  const int horizon = config.features.horizon;
  double policy_diff = 0.0, entering_diff = 0.0, predictor_diff = 0.0;
  int windows = 0, padded = 0, entering = 0, leaving = 0;
  for (int e = 0; e < kEpisodes; ++e) {
    ga::toy::Observation obs = env.reset(1000 + e);
    // The ego drives a seeded random sequence, not the policy's actions: the situations covered
    // (late entries, vehicles leaving) then do not depend on what the training learned.
    std::mt19937_64 drive(1000 + e);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    ga::ActingState acting(/*record_prediction=*/with_predictor);
    std::deque<gin::Frame> history;
    for (int t = 0; t < kStepsPerEpisode; ++t) {
      const ga::ActResult act =
          agent->act(acting, obs.frame, obs.path, ga::ActMode::kDeterministic);
      ASSERT_EQ(act.prediction.has_value(), with_predictor);
      history.push_back(obs.frame);
      if (static_cast<int>(history.size()) > h) history.pop_front();
      const auto window = acting_window(history, h);
      const gf::SocialGraphBatch g = builder.build_batch({gf::FrameWindow::of(window)});
      torch::Tensor path = torch::empty({1, gin::replay::kPathFeatureCount});
      for (int i = 0; i < gin::replay::kPathFeatureCount; ++i) path[0][i] = obs.path[i];

      torch::NoGradGuard no_grad;
      const torch::Tensor action =
          policy.forward({g.nodes, g.adjacency, g.positions, g.mask, path}).toTensor();
      double d = 0.0;
      for (int i = 0; i < gin::replay::kActionCount; ++i)
        d = std::max(d, std::abs(action[0][i].item<double>() - act.action[i]));
      policy_diff = std::max(policy_diff, d);

      // The window's situation: padding, a slot that entered mid-window, a vehicle that left.
      const torch::Tensor valid = g.valid[0], mask = g.mask[0];
      bool entered = false;
      for (int f = 0; f < h; ++f)
        for (int64_t n = 0; n < valid.size(0); ++n)
          entered = entered ||
                    (window[f] && valid[n].item<float>() > 0.f && mask[f][n].item<float>() == 0.f);
      bool left = false;
      for (int f = 0; f + 1 < h; ++f)
        if (window[f])
          for (const auto& a : window[f]->agents) left = left || !has_id(obs.frame, a.id);
      ++windows;
      padded += window.front() == nullptr;
      entering += entered;
      leaving += left;
      if (entered) entering_diff = std::max(entering_diff, d);

      if (!with_predictor) {
        const ga::toy::StepResult r = env.step({uniform(drive), uniform(drive)});
        if (r.terminated || r.truncated) break;
        obs = r.observation;
        continue;
      }
      const ga::ActingPrediction& live_prediction = *act.prediction;
      const torch::Tensor predicted =
          predictor.forward({g.nodes, g.adjacency, g.mask, ga::last_displacement(g), g.positions})
              .toTensor();
      ASSERT_EQ(predicted.sizes(), (std::vector<int64_t>{1, config.features.nodes, horizon, 2}));
      const torch::Tensor slots = torch::nonzero(valid).flatten();
      ASSERT_EQ(slots.size(0), static_cast<int64_t>(live_prediction.future.size()));
      for (int64_t k = 0; k < slots.size(0); ++k) {
        const torch::Tensor p = predicted[0][slots[k].item<int64_t>()];  // [T, 2]
        for (int s = 0; s < horizon; ++s) {
          const gin::Vec2& q = live_prediction.future[k][s + 1];  // [0] is the current position
          predictor_diff = std::max({predictor_diff, std::abs(p[s][0].item<double>() - q.x),
                                     std::abs(p[s][1].item<double>() - q.y)});
        }
      }

      const ga::toy::StepResult r = env.step({uniform(drive), uniform(drive)});
      if (r.terminated || r.truncated) break;
      obs = r.observation;
    }
  }
  RecordProperty("policy_max_abs_diff", std::to_string(policy_diff));
  EXPECT_LT(policy_diff, kTolerance) << "over " << windows << " windows";
  EXPECT_LT(entering_diff, kTolerance) << "over the " << entering << " windows with a late entry";
  EXPECT_LT(predictor_diff, kTolerance);
  // The situations the comparison must have covered.
  EXPECT_GE(padded, kEpisodes * (h - 1));
  if (h > 1) {  // a single frame has no mid-window entries or departures
    EXPECT_GT(entering, 0);
    EXPECT_GT(leaving, 0);
  }
  std::printf(
      "ExportLive: %d windows (%d padded, %d with a late entry, %d after a vehicle left); "
      "max |policy.pt - agent| = %.3g (late entries %.3g), |predictor.pt - agent| = %.3g\n",
      windows, padded, entering, leaving, policy_diff, entering_diff, predictor_diff);
  fs::remove_all(root);
}

TEST(ExportLive, GinDriveRefusesAPolicyOfTheOlderInputFormat) {
  // A TorchScript policy without the format attribute, as gin export wrote before the mask went
  // per frame (format 1): gin-drive must say so in one line before it starts SUMO.
  const fs::path root = fresh_dir("old_format");
  torch::jit::Module old(c10::QualifiedName("__torch__.gin.Policy"));
  old.define(R"(
def forward(self, nodes, adjacency, positions, mask, path_features):
    return path_features[:, 0:2]
)");
  const std::string file = (root / "policy.pt").string();
  old.save(file);
  // Format 2: the attribute is there, but the motion channels were absolute velocities and
  // F_k had no leader block.
  torch::jit::Module second = old.clone();
  second.register_attribute(gin::kExportFormatAttribute, c10::IntType::get(), int64_t{2});
  const std::string file2 = (root / "policy2.pt").string();
  second.save(file2);
  const std::string config = std::string(GIN_SOURCE_DIR) + "/experiments/configs/gin.yaml";
  for (const std::string& f : {file, file2}) {
    const gin_test::Result r = run_drive(f + " --config " + config + " --episodes 1");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_NE(r.output.find(f), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("input format changed"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("re-export"), std::string::npos) << r.output;
  }
  EXPECT_NE(
      run_drive(file2 + " --config " + config + " --episodes 1").output.find("input format 2"),
      std::string::npos);
  fs::remove_all(root);
}
