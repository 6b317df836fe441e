#include "experiments/export_checkpoint.h"

#include <string>

#include "algos/agent.h"
#include "algos/wcsac.h"
#include "gin/error.h"
#include "gin/features/social_graph.h"

namespace gin::experiments {

modules::ExportSizes export_sizes(const Config& config) {
  modules::ExportSizes sizes;
  sizes.channels = features::kNodeChannels;
  sizes.history = config.features.history;
  sizes.nodes = config.features.nodes;
  sizes.hops = config.features.hops;
  sizes.horizon = config.features.horizon;
  return sizes;
}

modules::ExportReport export_checkpoint(const Config& config, const std::string& checkpoint_dir,
                                        const std::string& out_dir) {
  auto agent = algos::make_agent(config);
  agent->load(checkpoint_dir);
  auto* gin_agent = dynamic_cast<algos::Wcsac*>(agent.get());
  if (!gin_agent || !gin_agent->encoder || !gin_agent->dap_head)
    throw UsageError("gin export: only GIN policies with the DAP head (algo.name gin, model.head "
                     "dap) can be exported; this run is '" + agent->name() + "' with head '" +
                     config.model.head + "'");
  return modules::export_torchscript(
      out_dir, gin_agent->encoder, gin_agent->dap_head, gin_agent->actor, gin_agent->decoder,
      export_sizes(config), config.seed);
}

void check_export_report(const modules::ExportReport& report) {
  if (report.policy_max_abs_diff > kExportTolerance ||
      report.predictor_max_abs_diff > kExportTolerance)
    throw Error("gin export: exported outputs differ from the native modules by more than " +
                std::to_string(kExportTolerance) + " (policy " +
                std::to_string(report.policy_max_abs_diff) + ", predictor " +
                std::to_string(report.predictor_max_abs_diff) + ")");
}

}  // namespace gin::experiments
