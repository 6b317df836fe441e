// Trajectory decoder and the pooling heads.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>

#include "gin/error.h"
#include "modules/decoder.h"
#include "modules/detail/random_mask.h"
#include "modules/heads.h"
#include "tests/modules/module_checks.h"

namespace gm = gin::modules;
using gm::testing::max_abs;
using torch::indexing::Slice;

namespace {
constexpr int64_t kB = 2, kN = 4, kT = 6, kDz = 10, kLayers = 2;

at::Generator generator(uint64_t seed) { return at::make_generator<at::CPUGeneratorImpl>(seed); }

struct DecoderInputs {
  torch::Tensor hidden, last, current, teacher;
};
DecoderInputs decoder_inputs() {
  torch::manual_seed(3);
  return {torch::randn({kLayers, kB * kN, kDz}), torch::randn({kB, kN, 2}) * 0.5,
          torch::randn({kB, kN, 2}) * 10.0, torch::randn({kB, kN, kT, 2}) * 0.5};
}
gm::TrajectoryDecoder small_decoder() {
  return gm::TrajectoryDecoder(gm::TrajectoryDecoderOptions().gru_hidden(kDz).gru_layers(kLayers));
}
}  // namespace

TEST(TrajectoryDecoder, ShapesAndCumulativePositions) {
  auto dec = small_decoder();
  dec->eval();
  const auto in = decoder_inputs();
  const gm::DecoderOutput out = dec->forward(in.hidden, in.last, in.current, kT);
  EXPECT_EQ(out.positions.sizes(), (std::vector<int64_t>{kB, kN, kT, 2}));
  EXPECT_EQ(out.displacements.sizes(), (std::vector<int64_t>{kB, kN, kT, 2}));
  // positions_t = current + sum_{s <= t} displacement_s, summed by hand.
  torch::Tensor expected = in.current.clone();
  for (int64_t t = 0; t < kT; ++t) {
    expected = expected + out.displacements.select(2, t);
    EXPECT_LT(max_abs(out.positions.select(2, t), expected), 1e-5) << "step " << t;
  }
}

TEST(TrajectoryDecoder, FirstStepIsSkipConnectionOverTheGruOutput) {
  auto dec = small_decoder();
  dec->eval();
  const auto in = decoder_inputs();
  const auto out = dec->forward(in.hidden, in.last, in.current, 1);
  // One step by hand: GRU -> tanh -> linear, plus the input displacement.
  auto [seq, h] = dec->gru->forward(in.last.reshape({kB * kN, 1, 2}), in.hidden);
  const torch::Tensor by_hand =
      (dec->output->forward(torch::tanh(seq)) + in.last.reshape({kB * kN, 1, 2})).view({kB, kN, 2});
  EXPECT_LT(max_abs(out.displacements.select(2, 0), by_hand), 1e-6);
}

TEST(TrajectoryDecoder, TeacherForcing) {
  torch::NoGradGuard g;
  auto dec = small_decoder();
  dec->eval();
  const auto in = decoder_inputs();
  const auto free_run = dec->forward(in.hidden, in.last, in.current, kT);
  // Ratio 0: the teacher is ignored.
  EXPECT_TRUE(
      torch::equal(dec->forward(in.hidden, in.last, in.current, kT, in.teacher, 0.0).positions,
                   free_run.positions));
  // Ratio 1: step t+1 reads the teacher's step t, so changing teacher step 3 changes only steps 4+.
  const auto forced = dec->forward(in.hidden, in.last, in.current, kT, in.teacher, 1.0);
  torch::Tensor other = in.teacher.clone();
  other.index_put_({Slice(), Slice(), 3}, 5.0);
  const auto forced2 = dec->forward(in.hidden, in.last, in.current, kT, other, 1.0);
  EXPECT_LT(max_abs(forced.displacements.narrow(2, 0, 4), forced2.displacements.narrow(2, 0, 4)),
            1e-7);
  EXPECT_GT(max_abs(forced.displacements.select(2, 4), forced2.displacements.select(2, 4)), 1e-4);
  EXPECT_GT(max_abs(forced.displacements, free_run.displacements), 1e-4);
  // A ratio in (0, 1) needs the caller's generator, and is reproducible with it.
  EXPECT_THROW(dec->forward(in.hidden, in.last, in.current, kT, in.teacher, 0.5), gin::Error);
  const auto a = dec->forward(in.hidden, in.last, in.current, kT, in.teacher, 0.5, generator(1));
  const auto b = dec->forward(in.hidden, in.last, in.current, kT, in.teacher, 0.5, generator(1));
  EXPECT_TRUE(torch::equal(a.positions, b.positions));
}

TEST(TrajectoryDecoder, DropoutOnlyInTrainingAndSeeded) {
  auto dec = small_decoder();
  const auto in = decoder_inputs();
  dec->train();
  EXPECT_THROW(dec->forward(in.hidden, in.last, in.current, kT), gin::Error);
  const auto a = dec->forward(in.hidden, in.last, in.current, kT, {}, 0.0, generator(2));
  const auto b = dec->forward(in.hidden, in.last, in.current, kT, {}, 0.0, generator(2));
  EXPECT_TRUE(torch::equal(a.positions, b.positions));
  dec->eval();
  const auto e = dec->forward(in.hidden, in.last, in.current, kT);
  EXPECT_GT(max_abs(a.positions, e.positions), 1e-5);
}

TEST(TrajectoryDecoder, GradientsCloneAndChecks) {
  auto dec = small_decoder();
  dec->train();
  const auto in = decoder_inputs();
  const torch::Tensor hidden = in.hidden.clone().requires_grad_(true);
  const auto out = dec->forward(hidden, in.last, in.current, kT, in.teacher, 0.5, generator(4));
  gm::testing::expect_gradients_everywhere(*dec, (out.displacements - in.teacher).abs().mean());
  EXPECT_TRUE(hidden.grad().defined());  // the prediction loss reaches the encoder
  auto copy = std::dynamic_pointer_cast<gm::TrajectoryDecoderImpl>(dec->clone());
  gm::testing::expect_clone_equal_and_distinct(*dec, *copy);
  EXPECT_THROW(dec->forward(in.hidden.narrow(0, 0, 1), in.last, in.current, kT), gin::Error);
}

// ---------------------------------------------------------------------------------------------
TEST(DapWeights, MatchHandValues) {
  const torch::Tensor p = torch::tensor({{{3.0f, 4.0f}, {0.0f, 0.0f}, {-6.0f, 8.0f}}});
  const torch::Tensor w = gm::dap_weights(p, 5.0);
  EXPECT_NEAR(w[0][0].item<double>(), std::exp(-1.0), 1e-6);
  EXPECT_NEAR(w[0][1].item<double>(), 1.0, 1e-6);
  EXPECT_NEAR(w[0][2].item<double>(), std::exp(-2.0), 1e-6);
  EXPECT_THROW(gm::dap_weights(p, 0.0), gin::Error);
}

TEST(FusionDapHead, EqualsHandComputedMeanOverValidNodes) {
  torch::manual_seed(5);
  gm::FusionDapHead head(gm::FusionDapHeadOptions().z_dim(kDz).out_dim(7).tau(5.0));
  const torch::Tensor z = torch::randn({1, 3, kDz});
  const torch::Tensor p = torch::tensor({{{3.0f, 4.0f}, {1.0f, 0.0f}, {0.0f, 0.0f}}});
  const torch::Tensor mask = torch::tensor({{1.0f, 1.0f, 0.0f}});
  torch::NoGradGuard g;
  torch::Tensor expected = torch::zeros({7});
  for (int i = 0; i < 2; ++i) {
    const torch::Tensor in = torch::cat({z[0][i], p[0][i]});
    const torch::Tensor h = torch::relu(torch::mv(head->fusion->weight, in) + head->fusion->bias);
    const double r = std::hypot(p[0][i][0].item<double>(), p[0][i][1].item<double>());
    expected += h * std::exp(-r / 5.0);
  }
  expected /= 2.0;  // two valid nodes; the masked one at (0, 0) would have had weight 1
  EXPECT_LT(max_abs(head->forward(z, p, mask)[0], expected), 1e-6);
  // Without distance weighting: the plain mean over valid nodes.
  gm::FusionDapHead plain(
      gm::FusionDapHeadOptions().z_dim(kDz).out_dim(7).distance_weighting(false));
  plain->fusion->weight.copy_(head->fusion->weight);
  plain->fusion->bias.copy_(head->fusion->bias);
  const torch::Tensor local = torch::relu(head->fusion->forward(torch::cat({z, p}, 2)));
  EXPECT_LT(max_abs(plain->forward(z, p, mask)[0], (local[0][0] + local[0][1]) / 2.0), 1e-6);
}

TEST(FusionDapHead, MaskedNodesPermutationEmptyAndGradients) {
  torch::manual_seed(6);
  gm::FusionDapHead head(gm::FusionDapHeadOptions().z_dim(kDz).out_dim(9));
  const torch::Tensor z = torch::randn({kB, kN, kDz});
  const torch::Tensor p = torch::randn({kB, kN, 2}) * 5.0;
  torch::Tensor mask = torch::ones({kB, kN});
  mask.index_put_({1, 2}, 0.0);
  const torch::Tensor hg = head->forward(z, p, mask);
  EXPECT_EQ(hg.sizes(), (std::vector<int64_t>{kB, 9}));
  {
    torch::NoGradGuard g;
    torch::Tensor z2 = z.clone(), p2 = p.clone();
    z2.index_put_({1, 2}, 50.0);
    p2.index_put_({1, 2}, 0.0);
    EXPECT_LT(max_abs(head->forward(z2, p2, mask), hg), 1e-6);
    const torch::Tensor perm = torch::tensor({0, 2, 3, 1});
    EXPECT_LT(max_abs(head->forward(z.index_select(1, perm), p.index_select(1, perm),
                                    mask.index_select(1, perm)),
                      hg),
              1e-5);
    EXPECT_TRUE(torch::equal(head->forward(z, p, torch::zeros({kB, kN})), torch::zeros({kB, 9})));
    EXPECT_THROW(head->forward(z, p, torch::ones({kB, kN + 1})), gin::Error);
  }
  gm::testing::expect_gradients_everywhere(*head, (hg * torch::randn_like(hg)).sum());
  auto copy = std::dynamic_pointer_cast<gm::FusionDapHeadImpl>(head->clone());
  gm::testing::expect_clone_equal_and_distinct(*head, *copy);
}

TEST(MaxPoolHead, MaxOverValidVehicles) {
  torch::manual_seed(8);
  gm::MaxPoolHead head(gm::MaxPoolHeadOptions().in_features(9).out_dim(5));
  const torch::Tensor x = torch::randn({kB, kN, 9});
  torch::Tensor mask = torch::ones({kB, kN});
  mask.index_put_({0, 1}, 0.0);
  const torch::Tensor out = head->forward(x, mask);
  EXPECT_EQ(out.sizes(), (std::vector<int64_t>{kB, 5}));
  {
    torch::NoGradGuard g;
    const torch::Tensor local = torch::tanh(head->linear->forward(x));
    const torch::Tensor valid0 = local[0].index_select(0, torch::tensor({0, 2, 3}));
    EXPECT_LT(max_abs(out[0], std::get<0>(valid0.max(0))), 1e-7);
    EXPECT_LT(max_abs(out[1], std::get<0>(local[1].max(0))), 1e-7);
    torch::Tensor x2 = x.clone();
    x2.index_put_({0, 1}, 100.0);  // masked
    EXPECT_TRUE(torch::equal(head->forward(x2, mask), out));
    EXPECT_TRUE(torch::equal(head->forward(x, torch::zeros({kB, kN})), torch::zeros({kB, 5})));
  }
  gm::testing::expect_gradients_everywhere(*head, (out * torch::randn_like(out)).sum());
  auto copy = std::dynamic_pointer_cast<gm::MaxPoolHeadImpl>(head->clone());
  gm::testing::expect_clone_equal_and_distinct(*head, *copy);
}

// model.maxpool_hidden: each vehicle's features beside the ego's (slot 0) through a ReLU layer,
// then Linear + tanh and the max over valid vehicles.
TEST(MaxPoolHead, HiddenLayerReadsEachVehicleBesideTheEgo) {
  torch::manual_seed(9);
  gm::MaxPoolHead head(gm::MaxPoolHeadOptions().in_features(9).out_dim(5).hidden(7));
  ASSERT_TRUE(head->hidden);
  EXPECT_EQ(head->hidden->weight.sizes(), (std::vector<int64_t>{7, 18}));
  const torch::Tensor x = torch::randn({kB, kN, 9});
  torch::Tensor mask = torch::ones({kB, kN});
  mask.index_put_({0, 2}, 0.0);
  const torch::Tensor out = head->forward(x, mask);
  EXPECT_EQ(out.sizes(), (std::vector<int64_t>{kB, 5}));
  {
    torch::NoGradGuard g;
    for (int64_t b = 0; b < kB; ++b) {
      torch::Tensor best = torch::full({5}, -2.0);
      for (int64_t n = 0; n < kN; ++n) {
        if (mask[b][n].item<float>() == 0.0f) continue;
        const torch::Tensor in = torch::cat({x[b][n], x[b][0]}).unsqueeze(0);
        const torch::Tensor local =
            torch::tanh(head->linear->forward(torch::relu(head->hidden->forward(in))))[0];
        best = torch::maximum(best, local);
      }
      EXPECT_LT(max_abs(out[b], best), 1e-6) << "batch element " << b;
    }
    // The ego's row reaches every vehicle's term: changing it changes the output beyond what the
    // ego's own term could (the other vehicles' terms move too).
    torch::Tensor x2 = x.clone();
    x2.index_put_({torch::indexing::Slice(), 0}, x[0][0] * 3.0 + 1.0);
    torch::Tensor only_ego = torch::zeros({kB, kN});
    only_ego.index_put_({torch::indexing::Slice(), 1}, 1.0);
    EXPECT_GT(max_abs(head->forward(x2, only_ego), head->forward(x, only_ego)), 1e-4);
    torch::Tensor x3 = x.clone();
    x3.index_put_({0, 2}, 100.0);  // masked
    EXPECT_TRUE(torch::equal(head->forward(x3, mask), out));
  }
  gm::testing::expect_gradients_everywhere(*head, (out * torch::randn_like(out)).sum());
  auto copy = std::dynamic_pointer_cast<gm::MaxPoolHeadImpl>(head->clone());
  gm::testing::expect_clone_equal_and_distinct(*head, *copy);
}

TEST(TrajectoryDecoder, FusedInferenceStepMatchesNativeGru) {
  auto dec = small_decoder();
  dec->eval();
  const auto in = decoder_inputs();
  const torch::Tensor hidden = in.hidden.clone().requires_grad_(true);  // forces the native path
  const auto native = dec->forward(hidden, in.last, in.current, kT);
  torch::NoGradGuard g;
  const auto fused = dec->forward(in.hidden, in.last, in.current, kT);
  EXPECT_LT(max_abs(fused.positions, native.positions), 1e-5);
  EXPECT_GT(max_abs(native.displacements, in.last.unsqueeze(2)), 1e-4);
}

// In training with autograd the whole rollout is one node where the product kernels run
// (AVX-512 or AVX2, detail/gru_rollout.h; elsewhere the step-wise form runs and this checks that one). Both
// must equal the decoder written out step by step with torch::nn::GRU's forward and the same
// random draws (per step: the dropout mask, then the teacher-forcing coin): values, and the
// gradients of every parameter, the initial state, the last displacement and the teacher.
// Batches of 8 and 120 rows (one block, and several blocks over the threads); free running and
// coin-flip teacher forcing.
TEST(TrajectoryDecoder, TrainingRolloutEqualsStepwiseTorchDecoder) {
  constexpr double kKeep = 0.5;
  for (const int64_t batch : {kB, int64_t{30}}) {
    for (const double ratio : {0.0, 0.5}) {
      SCOPED_TRACE("batch " + std::to_string(batch) + ", teacher forcing " + std::to_string(ratio));
      const int64_t rows = batch * kN;
      gm::TrajectoryDecoder dec(
          gm::TrajectoryDecoderOptions().gru_hidden(kDz).gru_layers(kLayers).dropout(1.0 - kKeep));
      dec->train();
      torch::manual_seed(7);
      const torch::Tensor hidden = torch::randn({kLayers, rows, kDz}).requires_grad_(true);
      const torch::Tensor last = (torch::randn({batch, kN, 2}) * 0.5).requires_grad_(true);
      const torch::Tensor current = torch::randn({batch, kN, 2}) * 10.0;
      const torch::Tensor teacher = (torch::randn({batch, kN, kT, 2}) * 0.5).requires_grad_(true);
      const bool forcing = ratio > 0.0;
      const auto ours = dec->forward(hidden, last, current, kT, forcing ? teacher : torch::Tensor(),
                                     ratio, generator(11));
      at::Generator gen = generator(11);
      torch::Tensor input = last.reshape({rows, 1, 2}), state = hidden;
      const torch::Tensor truth = teacher.reshape({rows, kT, 2});
      std::vector<torch::Tensor> steps;
      for (int64_t t = 0; t < kT; ++t) {
        torch::Tensor out;
        std::tie(out, state) = dec->gru->forward(input, state);
        const torch::Tensor f = torch::tanh(out);
        const torch::Tensor kept =
            f * gm::detail::bernoulli_mask(f.sizes(), kKeep, 1.0 / kKeep, gen, f.options());
        const torch::Tensor displacement = dec->output->forward(kept) + input;
        steps.push_back(displacement);
        if (t + 1 == kT) break;
        input = displacement;
        if (forcing) {
          const torch::Tensor use =
              gm::detail::bernoulli_mask({rows, 1, 1}, ratio, 1.0, gen, f.options())
                  .to(torch::kBool);
          input = torch::where(use, truth.narrow(1, t, 1), displacement);
        }
      }
      const torch::Tensor ref =
          torch::cat(steps, 1).view({batch, kN, kT, 2}).cumsum(2) + current.unsqueeze(2);
      EXPECT_LT(max_abs(ours.positions, ref), 1e-5);
      std::vector<torch::Tensor> wrt = dec->parameters();
      wrt.push_back(hidden);
      wrt.push_back(last);
      if (forcing) wrt.push_back(teacher);
      const torch::Tensor probe = torch::randn(ref.sizes());
      const auto g = torch::autograd::grad({(ours.positions * probe).sum()}, wrt);
      const auto g_ref = torch::autograd::grad({(ref * probe).sum()}, wrt);
      for (size_t i = 0; i < wrt.size(); ++i) {
        EXPECT_GT(g_ref[i].abs().max().item<double>(), 0.0) << "gradient " << i;
        EXPECT_LT(max_abs(g[i], g_ref[i]),
                  1e-4 * std::max(1.0, g_ref[i].abs().max().item<double>()))
            << "gradient " << i;
      }
    }
  }
}

// With autograd the decoder runs on the training rollout (detail/gru_rollout.h) where the
// product kernels run (AVX-512 or AVX2): its positions and every gradient equal a decoder written out with
// torch::nn::GRU's own forward (teacher forcing 1, no dropout: deterministic).
TEST(TrajectoryDecoder, TrainingStepsEqualTorchGruInValuesAndGradients) {
  gm::TrajectoryDecoder dec(
      gm::TrajectoryDecoderOptions().gru_hidden(kDz).gru_layers(kLayers).dropout(0.0));
  dec->train();
  const auto in = decoder_inputs();
  const torch::Tensor hidden = in.hidden.clone().requires_grad_(true);
  const auto ours = dec->forward(hidden, in.last, in.current, kT, in.teacher, 1.0);
  // The reference: the same loop on gru->forward.
  torch::Tensor input = in.last.reshape({kB * kN, 1, 2}), state = hidden;
  std::vector<torch::Tensor> steps;
  for (int64_t t = 0; t < kT; ++t) {
    torch::Tensor out;
    std::tie(out, state) = dec->gru->forward(input, state);
    steps.push_back(dec->output->forward(torch::tanh(out)) + input);
    input = in.teacher.reshape({kB * kN, kT, 2}).narrow(1, t, 1);
  }
  const torch::Tensor ref =
      torch::cat(steps, 1).view({kB, kN, kT, 2}).cumsum(2) + in.current.unsqueeze(2);
  EXPECT_LT(max_abs(ours.positions, ref), 1e-5);
  std::vector<torch::Tensor> wrt = dec->parameters();
  wrt.push_back(hidden);
  const torch::Tensor probe = torch::randn(ref.sizes());
  const auto g = torch::autograd::grad({(ours.positions * probe).sum()}, wrt);
  const auto g_ref = torch::autograd::grad({(ref * probe).sum()}, wrt);
  for (size_t i = 0; i < wrt.size(); ++i)
    EXPECT_LT(max_abs(g[i], g_ref[i]), 1e-4 * std::max(1.0, g_ref[i].abs().max().item<double>()))
        << "gradient " << i;
}
