// `gin train CONFIG [--set k=v]... [--run-dir DIR] [--resume]` and
// `gin eval RUN_OR_CHECKPOINT [--episodes N] [--seed S]`.
#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "algos/agent.h"
#include "envs/navigation_env.h"
#include "experiments/cli.h"
#include "experiments/commands/commands.h"
#include "experiments/signals.h"
#include "experiments/trainer.h"
#include "gin/error.h"
#include "gin/io/atomic_file.h"
#include "gin/seed.h"

namespace gin::experiments {

std::string default_run_dir(const Config& config, const std::string& config_path) {
  return "runs/" + config.method_label() + "-" +
         std::filesystem::path(config_path).stem().string() + "-seed" + std::to_string(config.seed);
}

void configure_torch(const Config& config) {
  torch::set_num_threads(config.train.threads);
  torch::manual_seed(derive_seed(config.seed, "torch_global"));
}

namespace {

struct TrainArgs {
  ConfigArgs config;
  std::string run_dir;
  bool resume = false;
};

int run_train(const TrainArgs& a) {
  const Config config = load_config(a.config.path, a.config.overrides);
  const std::string dir = a.run_dir.empty() ? default_run_dir(config, a.config.path) : a.run_dir;
  const RunDirectory run = a.resume ? RunDirectory::open(dir) : RunDirectory::create(dir);
  setup_logging(config.log.level, run.log());
  spdlog::info("gin train {} -> {}{} (method {}, seed {}, {} steps)", a.config.path, run.root,
               a.resume ? " (resume)" : "", config.method_label(), config.seed,
               config.train.total_steps);
  configure_torch(config);
  std::unique_ptr<Trainer> made;
  try {
    made = std::make_unique<Trainer>(config, run, a.resume);
  } catch (...) {
    // A fresh run that could not even start leaves nothing behind that looks like a result.
    if (!a.resume) {
      std::error_code ec;
      std::filesystem::remove_all(run.root, ec);
    }
    throw;
  }
  Trainer& trainer = *made;
  const bool finished = trainer.run();
  std::cout << (finished ? "finished" : "stopped") << ": step " << trainer.state().step
            << ", run directory " << run.root << "\n";
  return 0;
}

struct EvalArgs {
  std::string path;
  int episodes = 0;
  long long seed = -1;
  std::string out;
};

void print_metrics_table(const EvaluationResult& r) {
  std::printf("%-16s %12s %12s\n", "metric", "mean", "std");
  for (const auto& [name, v] : metric_list(r.metrics))
    std::printf("%-16s %12.4f %12.4f\n", name.c_str(), v.mean, v.std);
  if (r.has_prediction) {
    std::printf("%-16s %12.4f\n", "ade_m", r.ade);
    if (r.fde > 0) std::printf("%-16s %12.4f\n", "fde_m", r.fde);
  }
  std::printf("episodes=%d\n", r.metrics.episodes);
}

void run_eval(const EvalArgs& a) {
  std::string checkpoint;
  const RunDirectory run = RunDirectory::from_run_or_checkpoint(a.path, &checkpoint);
  Config config = load_config(run.config());
  if (a.seed >= 0) config.seed = static_cast<std::uint64_t>(a.seed);
  const int episodes = a.episodes > 0 ? a.episodes : config.eval.episodes;
  setup_logging(config.log.level);
  configure_torch(config);
  const std::string dir = resolve_checkpoint_dir(checkpoint);
  if (dir.empty()) throw CheckpointError(checkpoint + ": not a complete checkpoint (no runner.yaml)");
  verify_checkpoint(dir);
  auto agent = algos::make_agent(config);
  agent->load(dir);
  envs::NavigationEnv env(config.env, config.seed);
  spdlog::info("evaluating {} on {} episodes (seed {})", dir, episodes, config.seed);
  const EvaluationResult r = evaluate(*agent, env, config, episodes);
  print_metrics_table(r);
  const std::string out = a.out.empty() ? run.eval_json() : a.out;
  io::write_file_atomic(out, evaluation_json(r, agent->env_steps(), dir));
  std::cout << "wrote " << out << "\n";
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  auto* cmd = app.add_subcommand("train", "train a policy with periodic evaluation and checkpoints");
  add_config_args(*cmd, args->config);
  cmd->add_option("--run-dir", args->run_dir, "run directory (default runs/METHOD-CONFIG-seedS)");
  cmd->add_flag("--resume", args->resume, "continue the run directory from its latest checkpoint");
  cmd->callback([args]() { run_train(*args); });
}

void add_eval_command(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  auto* cmd = app.add_subcommand("eval", "deterministic evaluation with the paper's navigation metrics");
  cmd->add_option("RUN_OR_CHECKPOINT", args->path, "run directory (best, else latest checkpoint) or a checkpoint folder")
      ->required();
  cmd->add_option("--episodes", args->episodes, "episodes (default eval.episodes of the run)");
  cmd->add_option("--seed", args->seed, "root seed of the evaluation episodes (default the run's)");
  cmd->add_option("--out", args->out, "where to write eval.json (default RUN/eval.json)");
  cmd->callback([args]() { run_eval(*args); });
}

}  // namespace gin::experiments
