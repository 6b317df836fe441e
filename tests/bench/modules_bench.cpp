// Neural-module timings at the paper's sizes (N 10, H 24, C 10, 64 channels, Dz 64, H_g 256).
// OpenBLAS is held at one thread and malloc tuned as in the gin executable:
//   ./build/release/tests/bench/bench_modules
// Prints figures only.
#include <benchmark/benchmark.h>
#include <torch/script.h>
#include <torch/torch.h>

#include <ATen/CPUGeneratorImpl.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "experiments/cli.h"
#include "gin/process.h"
#include "modules/actor_critic.h"
#include "modules/decoder.h"
#include "modules/encoders.h"
#include "modules/export.h"
#include "modules/heads.h"

namespace gm = gin::modules;

namespace {
constexpr int64_t kC = 10, kH = 24, kN = 10, kHops = 2, kFk = 5, kHorizon = 24;

struct Policy {
  gm::ContextEncoder encoder{gm::ContextEncoderOptions().in_channels(kC).hops(kHops)};
  gm::FusionDapHead head{gm::FusionDapHeadOptions()};
  gm::SquashedGaussianActor actor{gm::SquashedGaussianActorOptions(256 + kFk)};
  gm::TrajectoryDecoder decoder{gm::TrajectoryDecoderOptions()};
  Policy() {
    encoder->eval();
    head->eval();
    actor->eval();
    decoder->eval();
  }
};

struct Batch {
  torch::Tensor nodes, adjacency, positions, mask, path, last, teacher;
  explicit Batch(int64_t b) {
    torch::manual_seed(1);
    nodes = torch::randn({b, kC, kH, kN});
    torch::Tensor a = torch::rand({b, kHops + 1, kN, kN});
    a = a + a.transpose(2, 3);
    adjacency = a / a.sum(2, true);
    positions = torch::randn({b, kN, 2}) * 10;
    mask = (torch::rand({b, kN}) < 0.8).to(torch::kFloat);
    mask.select(1, 0).fill_(1.0);
    path = torch::randn({b, kFk});
    last = torch::randn({b, kN, 2}) * 0.5;
    teacher = torch::randn({b, kN, kHorizon, 2}) * 0.5;
  }
};

/// One untimed step (it pays for first-touch page faults), then the timed ones.
template <class Step>
void time_steps(benchmark::State& state, const Step& step) {
  step();
  for (auto _ : state) step();
}

/// The masked L1 prediction loss of the benchmarks (Eq. 6's form).
torch::Tensor prediction_loss(const gm::DecoderOutput& out, const Batch& x,
                              const torch::Tensor& valid) {
  return ((out.displacements - x.teacher).abs() * valid).sum() / (valid.sum() * kHorizon * 2);
}

/// One intra-op thread (as the figures), or GIN_BENCH_THREADS of them.
void one_thread() {
  const char* env = std::getenv("GIN_BENCH_THREADS");
  torch::set_num_threads(env != nullptr ? std::max(1, std::atoi(env)) : 1);
}
}  // namespace

/// Acting at batch 1: encoder + DAP + actor (deterministic), native C++ modules.
static void BM_ActNative(benchmark::State& state) {
  one_thread();
  Policy p;
  Batch x(1);
  torch::NoGradGuard g;
  auto step = [&] {
    const torch::Tensor z = p.encoder->forward(x.nodes, x.adjacency, x.mask).z;
    const torch::Tensor hg = p.head->forward(z, x.positions, x.mask);
    torch::Tensor a = p.actor->act_deterministic(torch::cat({hg, x.path}, 1));
    benchmark::DoNotOptimize(a.data_ptr<float>());
  };
  time_steps(state, step);
}
BENCHMARK(BM_ActNative)->Unit(benchmark::kMicrosecond);

/// Acting at batch 1 through the exported policy.pt (torch::jit::load).
static void BM_ActTorchScript(benchmark::State& state) {
  one_thread();
  Policy p;
  gm::ExportSizes sizes;
  sizes.channels = kC;
  sizes.history = kH;
  sizes.nodes = kN;
  sizes.hops = kHops;
  sizes.horizon = kHorizon;
  const auto dir =
      std::filesystem::temp_directory_path() / ("gin_bench_export_" + std::to_string(::getpid()));
  const auto report =
      gm::export_torchscript(dir.string(), p.encoder, p.head, p.actor, p.decoder, sizes);
  torch::jit::Module policy = torch::jit::load(report.policy_path);
  Batch x(1);
  torch::NoGradGuard g;
  std::vector<torch::jit::IValue> in{x.nodes, x.adjacency, x.positions, x.mask, x.path};
  auto step = [&] {
    torch::Tensor a = policy.forward(in).toTensor();
    benchmark::DoNotOptimize(a.data_ptr<float>());
  };
  time_steps(state, step);
  state.counters["export_max_abs_diff"] = report.policy_max_abs_diff;
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_ActTorchScript)->Unit(benchmark::kMicrosecond);

/// Predictor (encoder + 24-step decoder) at batch 1, native: the auxiliary-cost path.
static void BM_PredictNative(benchmark::State& state) {
  one_thread();
  Policy p;
  Batch x(1);
  torch::NoGradGuard g;
  auto step = [&] {
    const torch::Tensor h = p.encoder->forward(x.nodes, x.adjacency, x.mask).hidden;
    torch::Tensor pos = p.decoder->forward(h, x.last, x.positions, kHorizon).positions;
    benchmark::DoNotOptimize(pos.data_ptr<float>());
  };
  time_steps(state, step);
}
BENCHMARK(BM_PredictNative)->Unit(benchmark::kMicrosecond);

/// Encoder forward without gradients at batch B (WCSAC encodes s and s' each update).
static void BM_EncoderNoGrad(benchmark::State& state) {
  one_thread();
  Policy p;
  Batch x(state.range(0));
  torch::NoGradGuard g;
  auto step = [&] {
    torch::Tensor z = p.encoder->forward(x.nodes, x.adjacency, x.mask).z;
    benchmark::DoNotOptimize(z.data_ptr<float>());
  };
  time_steps(state, step);
}
BENCHMARK(BM_EncoderNoGrad)->Arg(1)->Arg(1000)->Unit(benchmark::kMillisecond)->MinTime(2.0);

/// Only the three graph-conv blocks at batch B (no GRU), node-major matrix-product form.
static void BM_GraphBlocksNodeMajorNoGrad(benchmark::State& state) {
  one_thread();
  Policy p;
  Batch x(state.range(0));
  torch::NoGradGuard g;
  const torch::Tensor in = x.nodes.permute({0, 3, 2, 1}).contiguous();
  auto step = [&] {
    torch::Tensor h = in;
    for (const auto& block : *p.encoder->social->blocks)
      h = block->as<gm::GraphConvBlock>()->forward_node_major(h, x.adjacency);
    benchmark::DoNotOptimize(h.data_ptr<float>());
  };
  time_steps(state, step);
}
BENCHMARK(BM_GraphBlocksNodeMajorNoGrad)
    ->Arg(1)
    ->Arg(10)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

/// The encoder's GRU alone (2 x 64 over H 24 for B*N sequences of 64 channels).
static void BM_EncoderGruNoGrad(benchmark::State& state) {
  one_thread();
  Policy p;
  const int64_t b = state.range(0);
  torch::manual_seed(2);
  const torch::Tensor in = torch::randn({b * kN, kH, 64});
  torch::NoGradGuard g;
  auto step = [&] {
    torch::Tensor h = std::get<1>(p.encoder->social->gru->forward(in));
    benchmark::DoNotOptimize(h.data_ptr<float>());
  };
  time_steps(state, step);
}
BENCHMARK(BM_EncoderGruNoGrad)->Arg(1000)->Unit(benchmark::kMillisecond)->MinTime(2.0);

/// The same three blocks in the conv2d (oneDNN) + einsum form, [B, C, T, N].
static void BM_GraphBlocksConvFormNoGrad(benchmark::State& state) {
  one_thread();
  Policy p;
  Batch x(state.range(0));
  torch::NoGradGuard g;
  auto step = [&] {
    torch::Tensor h = x.nodes;
    for (const auto& block : *p.encoder->social->blocks)
      h = block->as<gm::GraphConvBlock>()->forward(h, x.adjacency);
    benchmark::DoNotOptimize(h.data_ptr<float>());
  };
  time_steps(state, step);
}
BENCHMARK(BM_GraphBlocksConvFormNoGrad)
    ->Arg(1)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

/// One prediction update at batch B: encoder + decoder (teacher forcing 0.5, dropout), masked
/// L1 loss, backward (no optimiser step).
static void BM_PredictionForwardBackward(benchmark::State& state) {
  one_thread();
  Policy p;
  p.encoder->train();
  p.decoder->train();
  Batch x(state.range(0));
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(3);
  const torch::Tensor valid = x.mask.view({x.mask.size(0), kN, 1, 1});
  auto step = [&] {
    p.encoder->zero_grad();
    p.decoder->zero_grad();
    const torch::Tensor h = p.encoder->forward(x.nodes, x.adjacency, x.mask).hidden;
    const auto out = p.decoder->forward(h, x.last, x.positions, kHorizon, x.teacher, 0.5, gen);
    const torch::Tensor loss = prediction_loss(out, x, valid);
    loss.backward();
    benchmark::DoNotOptimize(loss.data_ptr<float>());
  };
  time_steps(state, step);
}
BENCHMARK(BM_PredictionForwardBackward)->Arg(500)->Unit(benchmark::kMillisecond)->MinTime(3.0);

/// The prediction update's encoder part alone at batch B: forward with autograd and the
/// backward of a fixed projection of its hidden state.
static void BM_EncoderForwardBackward(benchmark::State& state) {
  one_thread();
  Policy p;
  p.encoder->train();
  Batch x(state.range(0));
  const torch::Tensor probe = torch::randn({2, state.range(0) * kN, 64});
  auto step = [&] {
    p.encoder->zero_grad();
    const torch::Tensor h = p.encoder->forward(x.nodes, x.adjacency, x.mask).hidden;
    const torch::Tensor loss = (h * probe).sum();
    loss.backward();
    benchmark::DoNotOptimize(loss.data_ptr<float>());
  };
  time_steps(state, step);
}
BENCHMARK(BM_EncoderForwardBackward)->Arg(500)->Unit(benchmark::kMillisecond)->MinTime(3.0);

/// The prediction update's decoder part alone at batch B: 24 autoregressive steps from a given
/// GRU state (teacher forcing 0.5, dropout), masked L1 loss, backward.
static void BM_DecoderForwardBackward(benchmark::State& state) {
  one_thread();
  Policy p;
  p.decoder->train();
  Batch x(state.range(0));
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(3);
  const torch::Tensor hidden = torch::randn({2, state.range(0) * kN, 64}, torch::requires_grad());
  const torch::Tensor valid = x.mask.view({x.mask.size(0), kN, 1, 1});
  auto step = [&] {
    p.decoder->zero_grad();
    const auto out = p.decoder->forward(hidden, x.last, x.positions, kHorizon, x.teacher, 0.5, gen);
    const torch::Tensor loss = prediction_loss(out, x, valid);
    loss.backward();
    benchmark::DoNotOptimize(loss.data_ptr<float>());
  };
  time_steps(state, step);
}
BENCHMARK(BM_DecoderForwardBackward)->Arg(500)->Unit(benchmark::kMillisecond)->MinTime(3.0);

int main(int argc, char** argv) {
  gin::prepare_process();  // as the gin executable
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
