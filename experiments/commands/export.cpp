// `gin export RUN_OR_CHECKPOINT [--out DIR]`: TorchScript policy.pt, predictor.pt and spec.json
// of a GIN run, checked against the native modules.
#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>

#include "algos/agent.h"
#include "algos/sac.h"
#include "experiments/cli.h"
#include "experiments/commands/commands.h"
#include "experiments/trainer.h"
#include "gin/error.h"
#include "gin/features/social_graph.h"
#include "modules/export.h"

namespace gin::experiments {
namespace {

/// Largest difference between exported and native outputs that `gin export` accepts.
constexpr double kExportTolerance = 1e-5;

struct ExportArgs {
  std::string path;
  std::string out;
};

void run_export(const ExportArgs& a) {
  std::string checkpoint;
  const RunDirectory run = RunDirectory::from_run_or_checkpoint(a.path, &checkpoint);
  const Config config = load_config(run.config());
  setup_logging(config.log.level);
  const std::string dir = resolve_checkpoint_dir(checkpoint);
  if (dir.empty()) throw CheckpointError(checkpoint + ": not a complete checkpoint (no runner.yaml)");
  verify_checkpoint(dir);
  auto agent = algos::make_agent(config);
  agent->load(dir);
  auto* gin_agent = dynamic_cast<algos::Gin*>(agent.get());
  if (!gin_agent || !gin_agent->dap_head)
    throw UsageError("gin export: only GIN policies with the DAP head (algo.name gin, model.head dap) "
                     "can be exported; this run is '" + agent->name() + "' with head '" +
                     config.model.head + "'");
  modules::ExportSizes sizes;
  sizes.channels = features::kNodeChannels;
  sizes.history = config.features.history;
  sizes.nodes = config.features.nodes;
  sizes.hops = config.features.hops;
  sizes.horizon = config.features.horizon;
  const std::string out = a.out.empty() ? run.export_dir() : a.out;
  const modules::ExportReport report = modules::export_torchscript(
      out, gin_agent->encoder, gin_agent->dap_head, gin_agent->actor, gin_agent->decoder, sizes,
      config.seed);
  std::cout << "policy:    " << report.policy_path << "  max |jit - native| = "
            << report.policy_max_abs_diff << "\n";
  if (!report.predictor_path.empty())
    std::cout << "predictor: " << report.predictor_path << "  max |jit - native| = "
              << report.predictor_max_abs_diff << "\n";
  std::cout << "spec:      " << report.spec_path << "\n";
  if (report.policy_max_abs_diff > kExportTolerance || report.predictor_max_abs_diff > kExportTolerance)
    throw Error("gin export: exported outputs differ from the native modules by more than " +
                std::to_string(kExportTolerance));
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  auto* cmd = app.add_subcommand("export", "TorchScript policy.pt + predictor.pt + spec.json, checked against native");
  cmd->add_option("RUN_OR_CHECKPOINT", args->path, "run directory (best, else latest checkpoint) or a checkpoint folder")
      ->required();
  cmd->add_option("--out", args->out, "output folder (default RUN/export)");
  cmd->callback([args]() { run_export(*args); });
}

}  // namespace gin::experiments
