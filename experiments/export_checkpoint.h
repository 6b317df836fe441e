#pragma once
/// The logic of `gin export` without the run directory: load an agent checkpoint, check that the
/// policy can be exported, write policy.pt, predictor.pt and spec.json, judge the differences.
/// Shared by the command and the test that compares the files with the live trained agent.
#include <string>

#include "gin/config.h"
#include "modules/export.h"

namespace gin::experiments {

/// Largest max |exported - native| that an export accepts (policy action, predicted positions).
constexpr double kExportTolerance = 1e-5;

/// The traced input sizes of a configuration (features.nodes, hops, horizon) for a state window
/// of `history` frames (the agent's: features.history, or 1 for the single-frame state).
modules::ExportSizes export_sizes(const Config& config, int history);

/// Builds the agent of `config` (algos::make_agent), loads it from `checkpoint_dir` (the agent's
/// files, as Wcsac::save writes them) and exports it into `out_dir`, the check inputs drawn from
/// config.seed. Every composition exports (SAC and WCSAC with their single-frame state, GIN with
/// social or vgru and either head) except two ablations, for which it throws UsageError: the HMM
/// state (filtered in Eigen, not traceable) and random_noise (no deterministic policy). Throws
/// whatever loading throws (CheckpointError). It neither verifies
/// checksums (the command does) nor judges the differences (check_export_report does).
modules::ExportReport export_checkpoint(const Config& config, const std::string& checkpoint_dir,
                                        const std::string& out_dir);

/// Throws gin::Error when an exported output differs from the native modules by more than
/// kExportTolerance.
void check_export_report(const modules::ExportReport& report);

}  // namespace gin::experiments
