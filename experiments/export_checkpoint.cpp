#include "experiments/export_checkpoint.h"

#include <string>
#include <vector>

#include "algos/agent.h"
#include "algos/wcsac.h"
#include "gin/error.h"
#include "gin/features/path_tracking.h"
#include "gin/features/social_graph.h"

namespace gin::experiments {

modules::ExportSizes export_sizes(const Config& config, int history) {
  modules::ExportSizes sizes;
  sizes.channels = features::kNodeChannels;
  sizes.history = history;
  sizes.nodes = config.features.nodes;
  sizes.hops = config.features.hops;
  sizes.horizon = config.features.horizon;
  sizes.path_features = features::state_path_features(config.features.leader);
  return sizes;
}

modules::ExportReport export_checkpoint(const Config& config, const std::string& checkpoint_dir,
                                        const std::string& out_dir) {
  auto agent = algos::make_agent(config);
  agent->load(checkpoint_dir);
  algos::Wcsac* w = agent.get();
  const EncoderKind encoder = config.model.encoder;
  if (encoder == EncoderKind::hmm || encoder == EncoderKind::random_noise)
    throw UsageError(std::string("gin export: this run's state encoder (model.encoder ") +
                     config::name_of(encoder) + ") cannot be exported: " +
                     (encoder == EncoderKind::hmm
                          ? "the HMM posterior is filtered in Eigen, outside torch, so there is "
                            "no graph to trace"
                          : "it draws new noise at every step, so there is no deterministic "
                            "policy") +
                     "; every other composition (sac, wcsac, gin with social or vgru, either "
                     "head) exports");
  modules::ExportedModel model;
  model.policy = [w](const std::vector<torch::Tensor>& in) { return w->policy_action(in); };
  if (w->has_predictor())
    model.predictor = modules::predictor_function(w->networks->encoder, w->networks->decoder,
                                                    config.features.horizon);
  model.modules = w->networks->policy_modules();
  model.encoder_kind = w->state_kind();
  model.head_kind = config::name_of(config.model.head);
  model.action_dim = w->networks->actor->options.action_dim();
  return modules::export_torchscript(out_dir, model, export_sizes(config, w->history()),
                                     config.seed);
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
