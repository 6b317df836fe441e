// `gin export RUN_OR_CHECKPOINT [--out DIR]`: TorchScript policy.pt, predictor.pt and spec.json
// of a trained policy (SAC, WCSAC, GIN and its variants), checked against the native modules
// (experiments/export_checkpoint.h).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>

#include "experiments/cli.h"
#include "experiments/commands/commands.h"
#include "experiments/export_checkpoint.h"
#include "experiments/run_dir.h"
#include "experiments/trainer.h"
#include "gin/error.h"

namespace gin::experiments {
namespace {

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
  if (dir.empty())
    throw CheckpointError(checkpoint + ": not a complete checkpoint (no runner.yaml)");
  verify_checkpoint(dir);
  const std::string out = a.out.empty() ? run.export_dir() : a.out;
  const modules::ExportReport report = export_checkpoint(config, dir, out);
  std::cout << "policy:    " << report.policy_path
            << "  max |jit - native| = " << report.policy_max_abs_diff << "\n";
  if (!report.predictor_path.empty())
    std::cout << "predictor: " << report.predictor_path
              << "  max |jit - native| = " << report.predictor_max_abs_diff << "\n";
  std::cout << "spec:      " << report.spec_path << "\n";
  check_export_report(report);
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  auto* cmd = app.add_subcommand(
      "export", "TorchScript policy.pt + predictor.pt + spec.json, checked against native");
  add_run_or_checkpoint_arg(*cmd, args->path);
  cmd->add_option("--out", args->out, "output folder (default RUN/export)");
  cmd->callback([args]() { run_export(*args); });
}

}  // namespace gin::experiments
