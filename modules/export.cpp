#include "modules/export.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/csrc/jit/api/module.h>
#include <torch/csrc/jit/frontend/tracer.h>
#include <torch/csrc/jit/serialization/import.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <vector>

#include "gin/error.h"
#include "gin/export_format.h"

namespace gin::modules {

namespace {

using Inputs = std::vector<torch::Tensor>;

/// For the duration of an export: every module in eval mode and no parameter requiring a
/// gradient (the tracer stores parameters as constants of the graph, which it refuses to do for
/// tensors that require grad); both restored when it goes out of scope.
class FrozenForExport {
 public:
  explicit FrozenForExport(const std::vector<torch::nn::Module*>& modules) {
    for (torch::nn::Module* m : modules) {
      GIN_CHECK(m != nullptr, "export: a null module in ExportedModel::modules");
      modes_.emplace_back(m, m->is_training());
      m->eval();
      for (torch::Tensor& p : m->parameters()) {
        grads_.emplace_back(p, p.requires_grad());
        p.requires_grad_(false);
      }
    }
  }
  ~FrozenForExport() {
    for (auto& [p, requires] : grads_) p.requires_grad_(requires);
    for (auto& [m, training] : modes_) m->train(training);
  }
  FrozenForExport(const FrozenForExport&) = delete;
  FrozenForExport& operator=(const FrozenForExport&) = delete;

 private:
  std::vector<std::pair<torch::nn::Module*, bool>> modes_;
  std::vector<std::pair<torch::Tensor, bool>> grads_;
};

/// Traces fn on the example inputs and wraps the graph as `forward` of a fresh module.
torch::jit::Module trace_module(const std::string& class_name, const Inputs& example,
                                const std::vector<std::string>& names, const ExportFn& fn,
                                const ExportSizes& sizes) {
  torch::jit::Stack stack(example.begin(), example.end());
  auto traced = torch::jit::tracer::trace(
      std::move(stack),
      [&fn](torch::jit::Stack in) -> torch::jit::Stack {
        Inputs tensors;
        for (const auto& v : in) tensors.push_back(v.toTensor());
        return {fn(tensors)};
      },
      [](const torch::autograd::Variable&) { return std::string(); },
      /*strict=*/true, /*force_outplace=*/false, /*self=*/nullptr, names);
  std::shared_ptr<torch::jit::Graph> graph = traced.first->graph;
  torch::jit::Module module(c10::QualifiedName("__torch__.gin." + class_name));
  graph->insertInput(0, "self")->setType(module._ivalue()->type());
  auto* function = module._ivalue()->compilation_unit()->create_function(
      c10::QualifiedName(*module.type()->name(), "forward"), graph);
  module.type()->addMethod(function);
  // A reader can tell this input format from an older one without running the graph.
  module.register_attribute(kExportFormatAttribute, c10::IntType::get(), kExportFormatVersion);
  module.register_attribute(kExportHistoryAttribute, c10::IntType::get(), sizes.history);
  module.register_attribute(kExportPathFeaturesAttribute, c10::IntType::get(), sizes.path_features);
  return module;
}

double max_abs_diff(const torch::Tensor& a, const torch::Tensor& b) {
  GIN_CHECK(a.sizes() == b.sizes(),
            "export check: shapes differ, " << a.sizes() << " vs " << b.sizes());
  return (a - b).abs().max().item<double>();
}

/// Random but plausible inputs: non-negative symmetric hop matrices normalised by column sums,
/// positions within tens of metres, and a per-frame mask as the social graph builds it: the ego
/// and about 70 % of the slots present at the last frame, each since a random frame of the
/// window (so some entered mid-window) and with random gaps before the last frame. Node
/// features are random in the masked entries too: the exported graphs must ignore them.
struct CheckInputs {
  torch::Tensor nodes, adjacency, positions, mask, path_features, last_displacement;
};

constexpr double kPresentSlotProbability = 0.7;
constexpr double kGapProbability = 0.1;

CheckInputs draw_inputs(const ExportSizes& s, at::Generator& gen) {
  CheckInputs in;
  const int64_t k = s.hops + 1;
  in.nodes = torch::randn({1, s.channels, s.history, s.nodes}, gen);
  torch::Tensor a = torch::rand({1, k, s.nodes, s.nodes}, gen);
  a = a + a.transpose(2, 3);
  in.adjacency = a / a.sum(2, true);
  in.positions = torch::randn({1, s.nodes, 2}, gen) * 10.0;
  torch::Tensor valid = torch::empty({1, 1, s.nodes}).bernoulli_(kPresentSlotProbability, gen);
  valid.index_put_({0, 0, 0}, 1.0);
  torch::Tensor entry = torch::randint(0, s.history, {1, 1, s.nodes}, gen);
  entry.index_put_({0, 0, 0}, 0);  // the ego is present in every frame
  const torch::Tensor frame = torch::arange(s.history).view({1, s.history, 1});
  torch::Tensor kept = torch::empty({1, s.history, s.nodes}).bernoulli_(1.0 - kGapProbability, gen);
  kept.select(1, s.history - 1).fill_(1.0);
  in.mask = (frame >= entry).to(torch::kFloat) * kept * valid;
  in.path_features = torch::randn({1, s.path_features}, gen);
  in.last_displacement = torch::randn({1, s.nodes, 2}, gen) * 0.5;
  return in;
}

std::string shape_json(std::initializer_list<int64_t> dims) {
  std::ostringstream os;
  os << "[";
  bool first = true;
  for (int64_t d : dims) {
    os << (first ? "" : ", ") << d;
    first = false;
  }
  os << "]";
  return os.str();
}

struct SpecEntry {
  std::string name, shape, units;
};

void write_entries(std::ostream& os, const std::vector<SpecEntry>& entries) {
  os << "[\n";
  for (size_t i = 0; i < entries.size(); ++i)
    os << "        {\"name\": \"" << entries[i].name << "\", \"shape\": " << entries[i].shape
       << ", \"dtype\": \"float32\", \"units\": \"" << entries[i].units << "\"}"
       << (i + 1 < entries.size() ? "," : "") << "\n";
  os << "      ]";
}

void write_spec(const std::string& spec_path, const ExportSizes& s, int64_t action_dim,
                const std::string& encoder_kind, const std::string& head_kind, bool with_predictor,
                double policy_diff, double predictor_diff) {
  const int64_t k = s.hops + 1;
  const SpecEntry nodes{"nodes", shape_json({1, s.channels, s.history, s.nodes}),
                        "social-graph node features [batch, channel, frame, node], ego in node 0; "
                        "units per channel as built by gin/features (m, rad, m/s, m/s^2, rad/s, "
                        "mask 0/1), ego frame at the reference frame"};
  const SpecEntry adjacency{"adjacency", shape_json({1, k, s.nodes, s.nodes}),
                            "hop matrices 0..L, normalised, ST-GCN convention (column w = what "
                            "node w gathers); dimensionless"};
  const SpecEntry positions{"positions", shape_json({1, s.nodes, 2}),
                            "current (x, y) of each node in the ego frame, m"};
  const SpecEntry mask{"mask", shape_json({1, s.history, s.nodes}),
                       "per-frame mask [batch, frame, node] (the social graph's mask, frame H-1 = "
                       "now): 1 where the node exists in that frame, 0 where it does not (not yet "
                       "seen, out of range, padding before the episode start) or the slot is "
                       "empty; the node is present when its last frame is 1"};
  const SpecEntry path{"path_features", shape_json({1, s.path_features}),
                       s.path_features > 5
                           ? "F_k: speed m/s, cross-track error m, heading error rad, the two "
                             "errors at the look-ahead point (m, rad); then the leader block: "
                             "gap m, closing speed m/s, 1/TTC 1/s, present (0/1), distance to "
                             "the next junction m (gin/features/path_tracking.h)"
                           : "F_k: speed m/s, cross-track error m, heading error rad, and the two "
                             "errors at the look-ahead point (m, rad)"};
  const SpecEntry last{"last_displacement", shape_json({1, s.nodes, 2}),
                       "last observed displacement per node (x, y), m per frame"};
  std::ofstream os(spec_path);
  GIN_CHECK(os.good(), "export: cannot write " << spec_path);
  os << "{\n  \"format\": \"gin-cpp TorchScript export\",\n  \"version\": " << kExportFormatVersion
     << ",\n  \"version_attribute\": \"" << kExportFormatAttribute << "\",\n"
     << "  \"path_features_attribute\": \"" << kExportPathFeaturesAttribute << "\",\n"
     << "  \"encoder\": \"" << encoder_kind << "\",\n"
     << "  \"head\": \"" << head_kind << "\",\n"
     << "  \"traced\": \"shapes are fixed to the ones below (batch 1); inputs are float32 on "
        "CPU\",\n"
     << "  \"models\": {\n    \"policy\": {\n      \"file\": \"policy.pt\",\n      \"inputs\": ";
  write_entries(os, {nodes, adjacency, positions, mask, path});
  os << ",\n      \"outputs\": ";
  write_entries(os, {{"action", shape_json({1, action_dim}),
                      "deterministic tanh(mean) in [-1, 1]: [acceleration (>= 0 throttle, < 0 "
                      "brake), steer]"}});
  os << ",\n      \"max_abs_diff_to_native\": " << policy_diff << "\n    }";
  if (with_predictor) {
    os << ",\n    \"predictor\": {\n      \"file\": \"predictor.pt\",\n      \"inputs\": ";
    write_entries(os, {nodes, adjacency, mask, last, positions});
    os << ",\n      \"outputs\": ";
    write_entries(os, {{"predicted_positions", shape_json({1, s.nodes, s.horizon, 2}),
                        "future (x, y) per node and frame in the ego frame, m"}});
    os << ",\n      \"max_abs_diff_to_native\": " << predictor_diff << "\n    }";
  }
  os << "\n  }\n}\n";
  GIN_CHECK(os.good(), "export: failed writing " << spec_path);
}

torch::Tensor apply_head(FusionDapHead& head, const torch::Tensor& z,
                         const torch::Tensor& positions, const torch::Tensor& mask) {
  return head->forward(z, positions, mask);
}
torch::Tensor apply_head(MaxPoolHead& head, const torch::Tensor& z, const torch::Tensor&,
                         const torch::Tensor& mask) {
  return head->forward(z, mask);
}
const char* head_name(const FusionDapHead&) { return config::name_of(HeadKind::dap); }
const char* head_name(const MaxPoolHead&) { return config::name_of(HeadKind::maxpool); }

/// A context encoder's Z -> head -> actor (and its hidden state -> decoder) as an ExportedModel.
template <class Head>
ExportedModel encoder_model(ContextEncoder encoder, Head head, SquashedGaussianActor actor,
                            TrajectoryDecoder decoder, const ExportSizes& sizes) {
  GIN_CHECK(encoder && head && actor, "export: encoder, head and actor are required");
  if (encoder->options.kind() == EncoderKind::random_noise)
    throw gin::Error("export: the random_noise encoder has no deterministic policy to export");
  GIN_CHECK(encoder->options.in_channels() == sizes.channels,
            "export: encoder expects " << encoder->options.in_channels() << " channels, sizes say "
                                       << sizes.channels);
  GIN_CHECK(head->options.out_dim() + sizes.path_features == actor->options.state_dim(),
            "export: actor state_dim " << actor->options.state_dim() << " != H_g "
                                       << head->options.out_dim() << " + F_k "
                                       << sizes.path_features);
  ExportedModel m;
  // As the agent acts: the encoder reads the per-frame mask, the head `valid`.
  m.policy = [encoder, head, actor](const Inputs& in) mutable {
    const torch::Tensor z = encoder->forward(in[0], in[1], in[3]).z;
    const torch::Tensor hg = apply_head(head, z, in[2], head_mask(in[3]));
    return actor->act_deterministic(torch::cat({hg, in[4]}, 1));
  };
  if (decoder) {
    m.predictor = predictor_function(encoder, decoder, sizes.horizon);
    m.modules.push_back(decoder.get());
  }
  m.modules.insert(m.modules.end(), {encoder.get(), head.get(), actor.get()});
  m.encoder_kind = config::name_of(encoder->options.kind());
  m.head_kind = head_name(head);
  m.action_dim = actor->options.action_dim();
  return m;
}

}  // namespace

ExportFn predictor_function(ContextEncoder encoder, TrajectoryDecoder decoder, int64_t horizon) {
  return [encoder, decoder, horizon](const Inputs& in) mutable {
    const torch::Tensor hidden = encoder->forward(in[0], in[1], in[2]).hidden;
    return decoder->forward(hidden, in[3], in[4], horizon).positions;
  };
}

torch::Tensor head_mask(const torch::Tensor& mask) {
  GIN_CHECK(mask.dim() == 3, "export: mask must be [B, H, N], got " << mask.sizes());
  return mask.select(1, mask.size(1) - 1);
}

ExportReport export_torchscript(const std::string& dir, const ExportedModel& model,
                                const ExportSizes& sizes, uint64_t seed, int checks) {
  GIN_CHECK(model.policy, "export: ExportedModel::policy is required");
  GIN_CHECK(checks > 0, "export: checks must be positive, got " << checks);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  GIN_CHECK(!ec, "export: cannot create directory " << dir << ": " << ec.message());

  ExportReport report;
  const std::filesystem::path root(dir);
  report.policy_path = (root / "policy.pt").string();
  report.spec_path = (root / "spec.json").string();
  const bool with_predictor = static_cast<bool>(model.predictor);
  if (with_predictor) report.predictor_path = (root / "predictor.pt").string();

  torch::NoGradGuard no_grad;
  const FrozenForExport frozen(model.modules);
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(seed);
  const CheckInputs example = draw_inputs(sizes, gen);
  trace_module(
      "Policy",
      {example.nodes, example.adjacency, example.positions, example.mask, example.path_features},
      {"nodes", "adjacency", "positions", "mask", "path_features"}, model.policy, sizes)
      .save(report.policy_path);
  if (with_predictor)
    trace_module("Predictor",
                 {example.nodes, example.adjacency, example.mask, example.last_displacement,
                  example.positions},
                 {"nodes", "adjacency", "mask", "last_displacement", "positions"}, model.predictor,
                 sizes)
        .save(report.predictor_path);

  // Reload from disk and compare with the same functions run natively on fresh inputs.
  torch::jit::Module policy = torch::jit::load(report.policy_path);
  torch::jit::Module predictor;
  if (with_predictor) predictor = torch::jit::load(report.predictor_path);
  for (int i = 0; i < checks; ++i) {
    const CheckInputs c = draw_inputs(sizes, gen);
    const Inputs policy_in{c.nodes, c.adjacency, c.positions, c.mask, c.path_features};
    const torch::Tensor jit_action =
        policy.forward(std::vector<torch::jit::IValue>(policy_in.begin(), policy_in.end()))
            .toTensor();
    report.policy_max_abs_diff =
        std::max(report.policy_max_abs_diff, max_abs_diff(jit_action, model.policy(policy_in)));
    if (with_predictor) {
      const Inputs predictor_in{c.nodes, c.adjacency, c.mask, c.last_displacement, c.positions};
      const torch::Tensor jit_positions =
          predictor
              .forward(std::vector<torch::jit::IValue>(predictor_in.begin(), predictor_in.end()))
              .toTensor();
      report.predictor_max_abs_diff =
          std::max(report.predictor_max_abs_diff,
                   max_abs_diff(jit_positions, model.predictor(predictor_in)));
    }
  }
  write_spec(report.spec_path, sizes, model.action_dim, model.encoder_kind, model.head_kind,
             with_predictor, report.policy_max_abs_diff, report.predictor_max_abs_diff);
  return report;
}

ExportReport export_torchscript(const std::string& dir, ContextEncoder encoder, FusionDapHead head,
                                SquashedGaussianActor actor, TrajectoryDecoder decoder,
                                const ExportSizes& sizes, uint64_t seed, int checks) {
  return export_torchscript(dir, encoder_model(encoder, head, actor, decoder, sizes), sizes, seed,
                            checks);
}

ExportReport export_torchscript(const std::string& dir, ContextEncoder encoder, MaxPoolHead head,
                                SquashedGaussianActor actor, TrajectoryDecoder decoder,
                                const ExportSizes& sizes, uint64_t seed, int checks) {
  GIN_CHECK(head && encoder && head->options.in_features() == encoder->output_dim(),
            "export: the max-pool head must read Z (in_features = Dz)");
  return export_torchscript(dir, encoder_model(encoder, head, actor, decoder, sizes), sizes, seed,
                            checks);
}

}  // namespace gin::modules
