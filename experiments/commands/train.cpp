// `gin train CONFIG [--set k=v]... [--run-dir DIR] [--resume] [--restarts N]` and
// `gin eval RUN_OR_CHECKPOINT [--episodes N] [--seed S] [--workers K] [--gui]`.
#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include <signal.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <algorithm>
#include <fstream>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "algos/agent.h"
#include "algos/wcsac.h"
#include "envs/env_pool.h"
#include "envs/navigation_env.h"
#include "experiments/child_process.h"
#include "experiments/cli.h"
#include "experiments/commands/commands.h"
#include "experiments/signals.h"
#include "experiments/trainer.h"
#include "gin/error.h"
#include "gin/io/atomic_file.h"
#include "gin/seed.h"
#include "experiments/simulators.h"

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
  int restarts = 0;
};

void note_in_log(const RunDirectory& run, const std::string& line) {
  spdlog::warn("{}", line);
  std::ofstream log(run.log(), std::ios::app);
  log << "[supervisor] " << line << "\n";
}

/// `gin train --restarts N`: the training runs in a child process, in its own process group so
/// that Ctrl-C reaches this parent, which passes SIGINT/SIGTERM on once. A child that dies from
/// any other signal (libsumo aborts the whole process on an internal assertion, see
/// envs/navigation_env.cpp; the OOM killer) is started again with --resume, which continues from
/// its latest checkpoint (from step 0 when it had none): at most N times. Exit codes pass through.
void supervise(const TrainArgs& a, const Config& config, const std::string& dir) {
  setup_logging(config.log.level);
  bool resume = a.resume;
  bool forwarded = false;  // a stop signal was passed on to the child
  for (int attempt = 0;; ++attempt) {
    std::vector<std::string> argv{"gin", "train", a.config.path, "--run-dir", dir};
    for (const auto& o : a.config.overrides) {
      argv.push_back("--set");
      argv.push_back(o);
    }
    if (resume) argv.push_back("--resume");
    ChildOptions child;
    child.own_process_group = true;
    child.environment = {"GIN_RESTART_COUNT=" + std::to_string(attempt)};
    bool forwarded_now = false;
    const ChildExit end = run_child(argv, child, &forwarded_now);
    forwarded = forwarded || forwarded_now;
    if (end.signal == 0) {
      if (end.exit_code == 0) return;
      throw Error("gin train: the training process ended with " + end.describe() +
                  " (its message is above)");
    }
    const bool crashed = !forwarded && end.signal != SIGINT && end.signal != SIGTERM;
    if (!crashed || attempt >= a.restarts)
      throw Error(
          "gin train: the training process died with " + end.describe() +
          (crashed ? "; no restart left (--restarts " + std::to_string(a.restarts) + ")" : ""));
    const bool started = std::filesystem::exists(dir + "/config.yaml");
    const std::string line = "the training process died with " + end.describe() + "; restart " +
                             std::to_string(attempt + 1) + " of " + std::to_string(a.restarts) +
                             (started ? " from the latest checkpoint" : " from the start");
    if (started)
      note_in_log(RunDirectory::open(dir), line);
    else
      spdlog::warn("{}", line);
    resume = started || a.resume;
  }
}

int run_train(const TrainArgs& a) {
  const Config config = load_config(a.config.path, a.config.overrides);
  const std::string dir = a.run_dir.empty() ? default_run_dir(config, a.config.path) : a.run_dir;
  if (a.restarts > 0) {
    // Refuse here what the child would refuse, so that the message comes once.
    if (!a.resume && std::filesystem::exists(dir)) RunDirectory::create(dir);
    if (a.resume) RunDirectory::open(dir);
    supervise(a, config, dir);
    return 0;
  }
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
  SimulationArgs simulation;
};

void print_metrics_table(const EvaluationResult& r, int graph_slots) {
  std::printf("%-16s %12s %12s\n", "metric", "mean", "std");
  for (const auto& [name, v] : metric_list(r.metrics))
    std::printf("%-16s %12.4f %12.4f\n", name.c_str(), v.mean, v.std);
  if (r.has_prediction) {
    std::printf("%-16s %12.4f\n", "ade_m", r.ade);
    if (r.fde > 0) std::printf("%-16s %12.4f\n", "fde_m", r.fde);
  }
  std::printf("episodes=%d\n", r.metrics.episodes);
  std::printf("%s\n", format_collision_counts(count_collisions(r.episodes)).c_str());
  std::printf("%s\n", format_scene_counts(count_scene(r.episodes, graph_slots)).c_str());
  // Episodes whose simulator failed are not in the metrics above (evaluate()).
  std::printf("sim_error_episodes=%d\n", r.sim_error_episodes);
}

void run_eval(const EvalArgs& a) {
  const int workers = resolve_workers(a.simulation);  // --gui without a display stops here
  std::string checkpoint;
  const RunDirectory run = RunDirectory::from_run_or_checkpoint(a.path, &checkpoint);
  Config config = load_config(run.config());
  if (a.seed >= 0) config.seed = static_cast<std::uint64_t>(a.seed);
  const int episodes = a.episodes > 0 ? a.episodes : config.eval.episodes;
  setup_logging(config.log.level);
  configure_torch(config);
  const std::string dir = resolve_checkpoint_dir(checkpoint);
  if (dir.empty())
    throw CheckpointError(checkpoint + ": not a complete checkpoint (no runner.yaml)");
  verify_checkpoint(dir);
  auto agent = algos::make_agent(config);
  agent->load(dir);
  // SUMO's messages beside the training's (RUN/sumo.log)
  envs::EnvPool pool(config.env, config.seed, std::min(workers, episodes),
                     simulator_options(run.root + "/sumo.log", a.simulation.gui));
  spdlog::info("evaluating {} on {} episodes (seed {}, {} simulators)", dir, episodes, config.seed,
               pool.size());
  const EvaluationResult r = evaluate(*agent, pool, config, episodes);
  print_metrics_table(r, config.features.nodes - 1);
  const std::string out = a.out.empty() ? run.eval_json() : a.out;
  io::write_file_atomic(out, evaluation_json(r, agent->env_steps(), dir));
  std::cout << "wrote " << out << "\n";
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  auto* cmd =
      app.add_subcommand("train", "train a policy with periodic evaluation and checkpoints");
  add_config_args(*cmd, args->config);
  cmd->add_option("--run-dir", args->run_dir, "run directory (default runs/METHOD-CONFIG-seedS)");
  cmd->add_flag("--resume", args->resume, "continue the run directory from its latest checkpoint");
  cmd->add_option("--restarts", args->restarts,
                  "run the training in a child process and restart it from its latest checkpoint "
                  "when it crashes, at most N times (default 0: no child process)")
      ->check(CLI::Range(0, 1000));
  cmd->callback([args]() { run_train(*args); });
}

void add_eval_command(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  auto* cmd =
      app.add_subcommand("eval", "deterministic evaluation with the paper's navigation metrics");
  add_run_or_checkpoint_arg(*cmd, args->path);
  cmd->add_option("--episodes", args->episodes, "episodes (default eval.episodes of the run)");
  cmd->add_option("--seed", args->seed, "root seed of the evaluation episodes (default the run's)");
  cmd->add_option("--out", args->out, "where to write eval.json (default RUN/eval.json)");
  add_simulation_args(*cmd, args->simulation, true);
  cmd->callback([args]() { run_eval(*args); });
}

}  // namespace gin::experiments
