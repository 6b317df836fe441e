// TorchScript export: files, spec, reload with torch::jit::load, and Python's torch.jit.load.
#include <gtest/gtest.h>
#include <torch/script.h>
#include <torch/torch.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gin/error.h"
#include "gin/export_format.h"
#include "modules/export.h"
#include "tests/modules/module_checks.h"

namespace gm = gin::modules;
namespace fs = std::filesystem;
using gm::testing::max_abs;
using torch::indexing::None;
using torch::indexing::Slice;

namespace {

struct Model {
  gm::ContextEncoder encoder{nullptr};
  gm::FusionDapHead head{nullptr};
  gm::SquashedGaussianActor actor{nullptr};
  gm::TrajectoryDecoder decoder{nullptr};
  gm::ExportSizes sizes;
};

Model small_model(const std::string& kind, bool own_motion = false) {
  torch::manual_seed(11);
  Model m;
  m.sizes.channels = 10;
  m.sizes.history = 8;
  m.sizes.nodes = 5;
  m.sizes.hops = 2;
  m.sizes.horizon = 6;
  m.encoder = gm::ContextEncoder(gm::ContextEncoderOptions()
                                     .kind(gin::config::named<gin::EncoderKind>(kind))
                                     .in_channels(10)
                                     .channels(16)
                                     .hops(2)
                                     .gru_hidden(12)
                                     .own_motion(own_motion));
  m.head = gm::FusionDapHead(gm::FusionDapHeadOptions().z_dim(12).out_dim(24));
  m.actor = gm::SquashedGaussianActor(gm::SquashedGaussianActorOptions(24 + 5).hidden(32));
  m.decoder = gm::TrajectoryDecoder(gm::TrajectoryDecoderOptions().gru_hidden(12));
  return m;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("gin_export_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

std::string read_all(const fs::path& p) {
  std::ifstream is(p);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

struct Inputs {
  torch::Tensor nodes, adjacency, positions, mask, path, last;
};
Inputs inputs(const gm::ExportSizes& s) {
  torch::manual_seed(99);
  Inputs in;
  in.nodes = torch::randn({1, s.channels, s.history, s.nodes});
  in.adjacency = gm::testing::random_adjacency(1, s.hops + 1, s.nodes);
  in.positions = torch::randn({1, s.nodes, 2}) * 10;
  // Per frame [1, H, N]: the ego and slot 1 throughout, slot 3 entered at frame 5 of 8 and
  // missed frame 6, slots 2 and 4 empty. Node features stay random where the mask is 0.
  in.mask = torch::zeros({1, s.history, s.nodes});
  in.mask.index_put_({0, Slice(), 0}, 1.0f);
  in.mask.index_put_({0, Slice(), 1}, 1.0f);
  in.mask.index_put_({0, Slice(5, None), 3}, 1.0f);
  in.mask.index_put_({0, 6, 3}, 0.0f);
  in.path = torch::randn({1, s.path_features});
  in.last = torch::randn({1, s.nodes, 2}) * 0.5;
  return in;
}

/// As the GIN agent computes it: the encoder reads the per-frame mask, the head its last frame.
torch::Tensor native_action(Model& m, const Inputs& in) {
  torch::NoGradGuard g;
  const torch::Tensor z = m.encoder->forward(in.nodes, in.adjacency, in.mask).z;
  const torch::Tensor valid = in.mask.select(1, m.sizes.history - 1);
  return m.actor->act_deterministic(
      torch::cat({m.head->forward(z, in.positions, valid), in.path}, 1));
}
torch::Tensor native_prediction(Model& m, const Inputs& in) {
  torch::NoGradGuard g;
  const torch::Tensor hidden = m.encoder->forward(in.nodes, in.adjacency, in.mask).hidden;
  return m.decoder->forward(hidden, in.last, in.positions, m.sizes.horizon).positions;
}

void write_tensor(std::ostream& os, const torch::Tensor& t) {
  const torch::Tensor c = t.contiguous().to(torch::kDouble);
  os << c.dim();
  for (auto d : c.sizes()) os << ' ' << d;
  os << '\n';
  const double* p = c.data_ptr<double>();
  os.precision(17);
  for (int64_t i = 0; i < c.numel(); ++i) os << p[i] << (i + 1 < c.numel() ? ' ' : '\n');
}

}  // namespace

TEST(Export, RoundTripMatchesNative) {
  for (const std::string kind : {"social", "vgru"}) {
    Model m = small_model(kind);
    m.decoder->train();  // export must evaluate in eval mode and restore the mode
    const fs::path dir = fresh_dir(kind);
    const gm::ExportReport r =
        gm::export_torchscript(dir.string(), m.encoder, m.head, m.actor, m.decoder, m.sizes, 1);
    EXPECT_LT(r.policy_max_abs_diff, 1e-5) << kind;
    EXPECT_LT(r.predictor_max_abs_diff, 1e-5) << kind;
    EXPECT_TRUE(m.decoder->is_training());
    EXPECT_TRUE(m.actor->is_training() && m.encoder->is_training() && m.head->is_training());
    for (const auto* f : {"policy.pt", "predictor.pt", "spec.json"})
      EXPECT_TRUE(fs::exists(dir / f)) << f;
    EXPECT_EQ(r.policy_path, (dir / "policy.pt").string());

    // An independent reload: same outputs as the native modules on a new input.
    m.decoder->eval();
    const Inputs in = inputs(m.sizes);
    torch::jit::Module policy = torch::jit::load((dir / "policy.pt").string());
    const torch::Tensor action =
        policy.forward({in.nodes, in.adjacency, in.positions, in.mask, in.path}).toTensor();
    EXPECT_EQ(action.sizes(), (std::vector<int64_t>{1, 2}));
    EXPECT_LT(max_abs(action, native_action(m, in)), 1e-5);
    torch::jit::Module predictor = torch::jit::load((dir / "predictor.pt").string());
    const torch::Tensor predicted =
        predictor.forward({in.nodes, in.adjacency, in.mask, in.last, in.positions}).toTensor();
    EXPECT_EQ(predicted.sizes(), (std::vector<int64_t>{1, 5, 6, 2}));
    EXPECT_LT(max_abs(predicted, native_prediction(m, in)), 1e-5);
    for (auto* file : {&policy, &predictor}) {
      ASSERT_TRUE(file->hasattr(gin::kExportFormatAttribute));
      EXPECT_EQ(file->attr(gin::kExportFormatAttribute).toInt(), gin::kExportFormatVersion);
    }
    // The mask is read per frame: the same slots present at the last frame but slot 3 there
    // throughout is another input.
    Inputs whole = in;
    whole.mask = in.mask.select(1, m.sizes.history - 1).unsqueeze(1).expand_as(in.mask).clone();
    const torch::Tensor whole_action =
        policy.forward({whole.nodes, whole.adjacency, whole.positions, whole.mask, whole.path})
            .toTensor();
    EXPECT_LT(max_abs(whole_action, native_action(m, whole)), 1e-5);
    EXPECT_GT(max_abs(whole_action, action), 1e-6);

    // An export holds the parameters of the moment it was made (no stale copy): change the
    // actor, export again: the new file follows the change, which the old file's action shows
    // to be material.
    {
      torch::NoGradGuard g;
      m.actor->mean_head->bias.add_(0.5);
    }
    const gm::ExportReport again = gm::export_torchscript((dir / "again").string(), m.encoder,
                                                          m.head, m.actor, m.decoder, m.sizes, 1);
    EXPECT_LT(again.policy_max_abs_diff, 1e-5);
    torch::jit::Module reexported = torch::jit::load(again.policy_path);
    const torch::Tensor moved =
        reexported.forward({in.nodes, in.adjacency, in.positions, in.mask, in.path}).toTensor();
    EXPECT_LT(max_abs(moved, native_action(m, in)), 1e-5);
    EXPECT_GT(max_abs(moved, action), 1e-3);

    const std::string spec = read_all(dir / "spec.json");
    for (const auto* key :
         {"\"policy\"", "\"predictor\"", "\"nodes\"", "\"adjacency\"", "\"positions\"", "\"mask\"",
          "\"path_features\"", "\"last_displacement\"", "\"float32\"", "[1, 10, 8, 5]",
          "[1, 3, 5, 5]", "[1, 8, 5]", "[1, 5, 6, 2]", "batch 1", "\"version\": 3",
          "\"gin_export_format\"", "\"gin_path_features\""})
      EXPECT_NE(spec.find(key), std::string::npos) << key;
    fs::remove_all(dir);
  }
}

TEST(Export, OwnMotionEncoderRoundTrips) {
  // The appended own-motion channels are computed inside the exported files: the inputs stay
  // the social graph's ten channels.
  Model m = small_model("social", true);
  const fs::path dir = fresh_dir("own_motion");
  const gm::ExportReport r =
      gm::export_torchscript(dir.string(), m.encoder, m.head, m.actor, m.decoder, m.sizes, 1);
  EXPECT_LT(r.policy_max_abs_diff, 1e-5);
  EXPECT_LT(r.predictor_max_abs_diff, 1e-5);
  m.decoder->eval();
  const Inputs in = inputs(m.sizes);
  torch::jit::Module policy = torch::jit::load((dir / "policy.pt").string());
  const torch::Tensor action =
      policy.forward({in.nodes, in.adjacency, in.positions, in.mask, in.path}).toTensor();
  EXPECT_LT(max_abs(action, native_action(m, in)), 1e-5);
  torch::jit::Module predictor = torch::jit::load((dir / "predictor.pt").string());
  const torch::Tensor predicted =
      predictor.forward({in.nodes, in.adjacency, in.mask, in.last, in.positions}).toTensor();
  EXPECT_LT(max_abs(predicted, native_prediction(m, in)), 1e-5);
  fs::remove_all(dir);
}

TEST(Export, WithoutDecoderAndRejectsRandomNoise) {
  Model m = small_model("social");
  const fs::path dir = fresh_dir("nodec");
  const auto r = gm::export_torchscript(dir.string(), m.encoder, m.head, m.actor,
                                        gm::TrajectoryDecoder{nullptr}, m.sizes);
  EXPECT_TRUE(r.predictor_path.empty());
  EXPECT_FALSE(fs::exists(dir / "predictor.pt"));
  EXPECT_EQ(read_all(dir / "spec.json").find("\"predictor\""), std::string::npos);
  fs::remove_all(dir);
  Model rn = small_model("random_noise");
  EXPECT_THROW(
      gm::export_torchscript(dir.string(), rn.encoder, rn.head, rn.actor, rn.decoder, rn.sizes),
      gin::Error);
  gm::ExportSizes wrong = m.sizes;
  wrong.path_features = 4;
  EXPECT_THROW(gm::export_torchscript(dir.string(), m.encoder, m.head, m.actor, m.decoder, wrong),
               gin::Error);
}

TEST(Export, LoadsInPythonTorch) {
  const char* python = "/usr/bin/python3";
  if (!fs::exists(python) ||
      std::system("/usr/bin/python3 -c 'import torch' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 with torch is not available: Python load not checked";
  Model m = small_model("social");
  const fs::path dir = fresh_dir("python");
  gm::export_torchscript(dir.string(), m.encoder, m.head, m.actor, m.decoder, m.sizes);
  m.decoder->eval();
  const Inputs in = inputs(m.sizes);
  {
    std::ofstream os(dir / "inputs.txt");
    for (const auto& t : {in.nodes, in.adjacency, in.positions, in.mask, in.path, in.last})
      write_tensor(os, t);
  }
  {
    std::ofstream py(dir / "check.py");
    py << R"PY(import sys, torch
d = sys.argv[1]
lines = open(d + "/inputs.txt").read().split("\n")
ts = []
for i in range(0, 12, 2):
    head = [int(v) for v in lines[i].split()]
    vals = [float(v) for v in lines[i + 1].split()]
    ts.append(torch.tensor(vals, dtype=torch.float32).reshape(head[1:]))
nodes, adjacency, positions, mask, path, last = ts
policy = torch.jit.load(d + "/policy.pt")
predictor = torch.jit.load(d + "/predictor.pt")
assert mask.shape == (1, 8, 5), mask.shape  # per frame [1, H, N]
assert policy.gin_export_format == 3 and predictor.gin_export_format == 3
with torch.no_grad():
    a = policy(nodes, adjacency, positions, mask, path)
    p = predictor(nodes, adjacency, mask, last, positions)
with open(d + "/python_out.txt", "w") as f:
    for t in (a, p):
        t = t.double().contiguous()
        f.write(" ".join(str(v) for v in [t.dim()] + list(t.shape)) + "\n")
        f.write(" ".join(repr(v) for v in t.flatten().tolist()) + "\n")
)PY";
  }
  const std::string cmd = std::string(python) + " " + (dir / "check.py").string() + " " +
                          dir.string() + " > " + (dir / "python_log.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_all(dir / "python_log.txt");
  std::ifstream is(dir / "python_out.txt");
  auto read_tensor = [&is]() {
    int64_t dim = 0;
    is >> dim;
    std::vector<int64_t> shape(dim);
    int64_t numel = 1;
    for (auto& d : shape) {
      is >> d;
      numel *= d;
    }
    std::vector<double> v(numel);
    for (auto& x : v) is >> x;
    return torch::tensor(v, torch::kDouble).reshape(shape).to(torch::kFloat);
  };
  const torch::Tensor py_action = read_tensor();
  const torch::Tensor py_positions = read_tensor();
  ASSERT_EQ(py_action.sizes(), (std::vector<int64_t>{1, 2}));
  ASSERT_EQ(py_positions.sizes(), (std::vector<int64_t>{1, 5, 6, 2}));
  EXPECT_LT(max_abs(py_action, native_action(m, in)), 1e-5);
  EXPECT_LT(max_abs(py_positions, native_prediction(m, in)), 1e-5);
  fs::remove_all(dir);
}

TEST(Export, MaxPoolHeadOverZ) {
  Model m = small_model("social");
  gm::MaxPoolHead head(gm::MaxPoolHeadOptions().in_features(12).out_dim(24));
  const fs::path dir = fresh_dir("maxpool");
  const auto r = gm::export_torchscript(dir.string(), m.encoder, head, m.actor,
                                        gm::TrajectoryDecoder{nullptr}, m.sizes);
  EXPECT_LT(r.policy_max_abs_diff, 1e-5);
  EXPECT_NE(read_all(dir / "spec.json").find("\"head\": \"maxpool\""), std::string::npos);
  const Inputs in = inputs(m.sizes);
  torch::jit::Module policy = torch::jit::load(r.policy_path);
  torch::NoGradGuard g;
  const torch::Tensor z = m.encoder->forward(in.nodes, in.adjacency, in.mask).z;
  const torch::Tensor native = m.actor->act_deterministic(
      torch::cat({head->forward(z, gm::head_mask(in.mask)), in.path}, 1));
  EXPECT_LT(
      max_abs(policy.forward({in.nodes, in.adjacency, in.positions, in.mask, in.path}).toTensor(),
              native),
      1e-5);
  fs::remove_all(dir);
  gm::MaxPoolHead wrong(gm::MaxPoolHeadOptions().in_features(9).out_dim(24));
  EXPECT_THROW(gm::export_torchscript(dir.string(), m.encoder, wrong, m.actor,
                                      gm::TrajectoryDecoder{nullptr}, m.sizes),
               gin::Error);
}
