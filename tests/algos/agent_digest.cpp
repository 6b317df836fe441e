// agent_digest: the numbers a fixed seed gives, for comparing two builds of the agents (a
// restructuring must not change them). Not a test: it prints, one line per quantity, the exact
// values (hexadecimal floating point) of every composition make_agent builds, trained on the
// toy traffic through the agent's API (uniform warm-up, sampled actions, updates, the auxiliary
// cost from step 150), then its deterministic and sampled actions on fixed observations and three
// updates of a save + load copy. Compare: agent_digest > a.txt (before), agent_digest > b.txt
// (after), diff a.txt b.txt. Single-threaded (torch::set_num_threads(1)).
// --checkpoints DIR: the "resumed" copy loads DIR/<case>/agent.pt when there is one (written by
// another build: old checkpoints must load and continue exactly), else the run writes it there.
#include <torch/torch.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "algos/agent.h"
#include "algos/wcsac.h"
#include "algos/hmm.h"
#include "tests/fixtures/toy_envs.h"
#include "gin/config.h"
#include "gin/io/atomic_file.h"
#include "test_configs.h"
#include "toy_loop.h"

namespace {

using namespace gin::algos;

void print_stats(const char* what, int i, const UpdateStats& s) {
  std::printf(
      "  %s %d q %a actor %a entropy %a cost %a %a kappa %a %a pred %a %a q %a qc %a "
      "cvar %a beta %a damp %a grads %a %a %a %a\n",
      what, i, s.q_loss, s.actor_loss, s.entropy_loss, s.cost_mean_loss, s.cost_variance_loss,
      s.kappa_loss, s.kappa, s.prediction_loss, s.prediction_ade, s.q_mean, s.qc_mean, s.cvar_mean,
      s.beta, s.damp, s.actor_grad_norm, s.critic_grad_norm, s.cost_grad_norm,
      s.prediction_grad_norm);
}

void print_action(const char* what, const ActResult& a) {
  std::printf("  %s %a %a hazard %d aux %a\n", what, a.action[0], a.action[1], a.hazard ? 1 : 0,
              a.aux_cost);
}

std::string hmm_file() {
  GaussianHmm hmm(3, kHmmObservationDim);
  Eigen::VectorXd pi(3);
  pi << 0.5, 0.3, 0.2;
  Eigen::MatrixXd a(3, 3);
  a << 0.8, 0.1, 0.1, 0.1, 0.8, 0.1, 0.1, 0.1, 0.8;
  Eigen::MatrixXd mu = Eigen::MatrixXd::Zero(3, kHmmObservationDim);
  mu(1, 0) = 5.0;
  mu(2, 1) = 3.0;
  const Eigen::MatrixXd var = Eigen::MatrixXd::Ones(3, kHmmObservationDim) * 4.0;
  hmm.set_parameters(pi, a, mu, var);
  const std::string file =
      std::filesystem::temp_directory_path().string() + "/agent_digest_hmm.txt";
  gin::io::write_file_atomic(file, hmm.to_text());
  return file;
}

void digest(const std::string& label, const gin::Config& config, const std::string& checkpoints) {
  std::printf("%s\n", label.c_str());
  auto agent = make_agent(config);
  toy::InteractingTrafficToy env(12);
  toy_loop::train(*agent, env, {300, 100, 100}, 3);
  std::printf("  env_steps %ld updates %ld transitions %ld\n", agent->env_steps(), agent->updates(),
              agent->replay().transitions());
  for (int i = 0; i < 3; ++i) print_stats("update", i, agent->update());
  const auto summary = toy_loop::evaluate(*agent, env, 2, 90);
  std::printf("  evaluate return %a cost %a action0 %a\n", summary.mean_return, summary.mean_cost,
              summary.mean_action0);
  std::string name = label;
  for (char& c : name)
    if (c == ' ') c = '_';
  const std::string dir = checkpoints.empty() ? std::filesystem::temp_directory_path().string() +
                                                    "/agent_digest_" + std::to_string(getpid())
                                              : checkpoints + "/" + name;
  const bool given = !checkpoints.empty() && std::filesystem::exists(dir + "/agent.pt");
  if (!given) {
    std::filesystem::remove_all(dir);
    agent->save(dir, /*with_replay=*/true);
  }
  auto copy = make_agent(config);
  copy->load(dir);
  if (checkpoints.empty()) std::filesystem::remove_all(dir);
  for (int i = 0; i < 3; ++i) {
    print_stats("original", i, agent->update());
    print_stats("resumed", i, copy->update());
  }
  // Acting on one episode's frames in each mode (the acting window fills over the steps).
  toy::Observation obs = env.reset(123);
  ActingState acting;
  for (int t = 0; t < 6; ++t) {
    print_action("deterministic", agent->act(acting, obs.frame, obs.path, ActMode::kDeterministic));
    obs = env.step({0.2, 0.0}).observation;
  }
  obs = env.reset(124);
  acting.reset();
  for (int t = 0; t < 6; ++t) {
    print_action("sample", agent->act(acting, obs.frame, obs.path, ActMode::kSample));
    print_action("uniform", agent->act(acting, obs.frame, obs.path, ActMode::kUniform));
    obs = env.step({0.2, 0.0}).observation;
  }
}

}  // namespace

int main(int argc, char** argv) {
  torch::set_num_threads(1);
  const std::string checkpoints =
      argc == 3 && std::string(argv[1]) == "--checkpoints" ? argv[2] : "";
  using gin::algos::testing::small_config;
  std::vector<std::pair<std::string, std::function<void(gin::Config&)>>> cases = {
      {"sac", [](gin::Config& c) { c = small_config("sac"); }},
      {"wcsac", [](gin::Config& c) { c = small_config("wcsac"); }},
      {"wcsac cost_constraint false",
       [](gin::Config& c) {
         c = small_config("wcsac");
         c.algo.cost_constraint = false;
       }},
      {"gin social dap", [](gin::Config& c) { c = small_config("gin"); }},
      {"gin social dap aux from 150",
       [](gin::Config& c) {
         c = small_config("gin");
         c.algo.aux_cost_start = 150;
       }},
      {"gin vgru",
       [](gin::Config& c) {
         c = small_config("gin");
         c.model.encoder = gin::EncoderKind::vgru;
       }},
      {"gin random_noise",
       [](gin::Config& c) {
         c = small_config("gin");
         c.model.encoder = gin::EncoderKind::random_noise;
       }},
      {"gin head maxpool",
       [](gin::Config& c) {
         c = small_config("gin");
         c.model.head = gin::HeadKind::maxpool;
       }},
      {"gin prediction false",
       [](gin::Config& c) {
         c = small_config("gin");
         c.algo.prediction = false;
       }},
      {"gin rl_grad_to_encoder",
       [](gin::Config& c) {
         c = small_config("gin");
         c.algo.rl_grad_to_encoder = true;
       }},
      {"gin freeze_encoder",
       [](gin::Config& c) {
         c = small_config("gin");
         c.algo.freeze_encoder = true;
       }},
      {"gin cost_constraint false",
       [](gin::Config& c) {
         c = small_config("gin");
         c.algo.cost_constraint = false;
       }},
      {"gin hmm",
       [](gin::Config& c) {
         c = small_config("gin");
         c.model.encoder = gin::EncoderKind::hmm;
         c.model.hmm_states = 3;
         c.model.pretrained_encoder = hmm_file();
       }},
  };
  for (auto& [label, make] : cases) {
    gin::Config config;
    make(config);
    config.algo.aux_cost_start = label == "gin social dap aux from 150" ? 150 : 0;
    digest(label, config, checkpoints);
  }
  return 0;
}
