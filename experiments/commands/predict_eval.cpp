// `gin predict-eval RUN_OR_CHECKPOINT --data FILE [--out JSON] [--batch B]`: masked ADE/FDE in
// metres and the per-step error curve of a predictor on a demonstration file, next to the
// constant-velocity floor. RUN_OR_CHECKPOINT: a `gin pretrain` run directory (its best epoch),
// a predictor file (*.pt written by gin pretrain, config.yaml found beside or above it), or a
// `gin train` GIN run / checkpoint (its online-trained encoder and decoder).
#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "algos/agent.h"
#include "algos/predictor_training.h"
#include "algos/wcsac.h"
#include "experiments/cli.h"
#include "experiments/commands/commands.h"
#include "experiments/commands/prediction.h"
#include "experiments/run_dir.h"
#include "experiments/trainer.h"
#include "gin/config.h"
#include "gin/error.h"
#include "gin/io/atomic_file.h"
#include "gin/seed.h"

namespace gin::experiments {
namespace fs = std::filesystem;
namespace {

void print_prediction_evaluation(const std::string& label, const algos::PredictionEvaluation& e,
                                 double dt) {
  std::printf("%-20s %10s %10s   (masked, m; %ld samples, %.0f valid node-steps)\n", "predictor",
              "ADE", "FDE", e.samples, e.model.count());
  std::printf("%-20s %10.3f %10.3f\n", label.c_str(), e.model.ade(), e.model.fde());
  std::printf("%-20s %10.3f %10.3f\n", "constant velocity", e.constant_velocity.ade(),
              e.constant_velocity.fde());
  const auto m = e.model.curve();
  const auto c = e.constant_velocity.curve();
  std::printf("per-step error (m):\n%8s %10s %10s\n", "t (s)", label.c_str(), "const-vel");
  for (std::size_t k = 0; k < m.size(); ++k)
    std::printf("%8.2f %10.3f %10.3f\n", dt * static_cast<double>(k + 1), m[k], c[k]);
}

std::string prediction_evaluation_json(const std::string& label, const std::string& data,
                                       const algos::PredictionEvaluation& e, double dt) {
  std::ostringstream out;
  auto errors = [&](const algos::PredictionErrors& p) {
    out << "{\"ade\": " << num(p.ade()) << ", \"fde\": " << num(p.fde()) << ", \"curve\": [";
    const auto c = p.curve();
    for (std::size_t k = 0; k < c.size(); ++k) out << (k ? ", " : "") << num(c[k]);
    out << "]}";
  };
  out << "{\n  \"predictor\": \"" << label << "\",\n  \"data\": \"" << data
      << "\",\n  \"samples\": " << e.samples
      << ",\n  \"valid_node_steps\": " << num(e.model.count()) << ",\n  \"dt\": " << num(dt)
      << ",\n  \"model\": ";
  errors(e.model);
  out << ",\n  \"constant_velocity\": ";
  errors(e.constant_velocity);
  out << "\n}\n";
  return out.str();
}

}  // namespace

void report_prediction_evaluation(const std::string& label, const std::string& data,
                                  const algos::PredictionEvaluation& e, double dt,
                                  const std::string& out) {
  print_prediction_evaluation(label, e, dt);
  io::write_file_atomic(out, prediction_evaluation_json(label, data, e, dt));
}

namespace {

struct PredictEvalArgs {
  std::string path;
  std::string data;
  std::string out;
  int batch = 128;
};

/// config.yaml in the folder of `file` or one of its two parents.
std::string config_near(const fs::path& file) {
  fs::path dir = file.parent_path();
  for (int up = 0; up < 3 && !dir.empty(); ++up, dir = dir.parent_path())
    if (fs::exists(dir / "config.yaml")) return (dir / "config.yaml").string();
  throw UsageError(file.string() + ": no config.yaml beside it or in the two folders above");
}

int run_predict_eval(const PredictEvalArgs& a) {
  const fs::path path(a.path);
  if (!fs::exists(path)) throw UsageError("'" + a.path + "' does not exist");
  std::unique_ptr<algos::Predictor> predictor;
  std::unique_ptr<algos::Wcsac> agent;  // keeps a GIN run's modules alive
  Config config;
  std::string label, out_default;
  if (fs::is_regular_file(path) || fs::exists(path / PretrainFiles::kBest)) {
    const fs::path file = fs::is_regular_file(path) ? path : path / PretrainFiles::kBest;
    const std::string config_path =
        fs::is_regular_file(path) ? config_near(file) : (path / "config.yaml").string();
    config = load_config(config_path);
    setup_logging(config.log.level);
    predictor = std::make_unique<algos::Predictor>(config.model, config.features, config.seed);
    predictor->load(file.string());
    label = config.method_label();
    out_default = (fs::path(config_path).parent_path() / PretrainFiles::kEval).string();
    spdlog::info("predictor {} (encoder {})", file.string(), config::name_of(config.model.encoder));
  } else {
    std::string checkpoint;
    const RunDirectory run = RunDirectory::from_run_or_checkpoint(a.path, &checkpoint);
    config = load_config(run.config());
    setup_logging(config.log.level);
    const std::string dir = resolve_checkpoint_dir(checkpoint);
    if (dir.empty()) throw CheckpointError(checkpoint + ": not a complete checkpoint");
    agent = algos::make_agent(config);
    agent->load(dir);
    if (!agent->has_predictor())
      throw UsageError(a.path + ": this run has no trained predictor (algo.name " +
                       config::name_of(config.algo.name) + ", model.encoder " +
                       config::name_of(config.model.encoder) + ")");
    predictor = std::make_unique<algos::Predictor>(agent->networks->encoder,
                                                   agent->networks->decoder);
    label = config.method_label();
    out_default = run.root + "/" + PretrainFiles::kEval;
    spdlog::info("GIN run {} checkpoint {}", run.root, dir);
  }
  torch::set_num_threads(config.train.threads);
  auto set = std::make_shared<const algos::DemonstrationSet>(algos::read_demonstrations(a.data));
  const algos::PredictionDataset data(set, config.features, {}, 1);
  if (data.size() == 0) throw DataError(a.data + ": no prediction sample");
  int successes = 0;
  for (const auto& e : set->episodes) successes += e.success ? 1 : 0;
  std::printf("data %s: %zu episodes (%d successful), %zu samples, H %d, T %d, dt %.3f s\n",
              a.data.c_str(), set->episodes.size(), successes, data.size(), config.features.history,
              config.features.horizon, set->dt);
  if (std::abs(set->dt - config.env.dt) > 1e-9)
    spdlog::warn("the data's dt {} differs from the predictor's env.dt {}", set->dt, config.env.dt);
  const auto e = algos::evaluate_predictor(*predictor, data, a.batch);
  const std::string out = a.out.empty() ? out_default : a.out;
  report_prediction_evaluation(label, a.data, e, set->dt, out);
  std::cout << "wrote " << out << "\n";
  return 0;
}

}  // namespace

void add_predict_eval_command(CLI::App& app) {
  auto args = std::make_shared<PredictEvalArgs>();
  auto* cmd =
      app.add_subcommand("predict-eval",
                         "masked ADE/FDE of a predictor and of constant velocity: gin predict-eval "
                         "RUN_OR_CHECKPOINT --data FILE");
  cmd->add_option("RUN_OR_CHECKPOINT", args->path,
                  "gin pretrain run, predictor .pt file, or gin train GIN run / checkpoint")
      ->required();
  cmd->add_option("--data", args->data, "demonstration file (gin collect)")->required();
  cmd->add_option("--out", args->out, "JSON file to write (default RUN/predict_eval.json)");
  cmd->add_option("--batch", args->batch, "samples per forward pass")->capture_default_str();
  cmd->callback([args]() { run_predict_eval(*args); });
}

}  // namespace gin::experiments
