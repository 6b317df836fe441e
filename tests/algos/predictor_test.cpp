// Masked ADE/FDE on hand-made cases, the constant-velocity floor, the prediction dataset,
// demonstration files, and offline predictor training (early stopping, best checkpoint).
#include <gtest/gtest.h>

#include <cstdio>
#include <torch/torch.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "algos/demonstrations.h"
#include "algos/predictor_training.h"
#include "algos/wcsac.h"
#include "gin/config.h"
#include "gin/error.h"
#include "tests/fixtures/scene_builders.h"

namespace {

using namespace gin::algos;
using torch::indexing::Slice;

// predicted / truth [1, 2, 2, 2], errors chosen as 3-4-5 triangles.
struct HandCase {
  torch::Tensor predicted = torch::zeros({1, 2, 2, 2});
  torch::Tensor truth = torch::zeros({1, 2, 2, 2});
  torch::Tensor mask = torch::ones({1, 2, 2});
  HandCase() {
    // node 0: step 1 error 5 (3, 4), step 2 error 10 (6, 8)
    truth[0][0][0][0] = 3.0;
    truth[0][0][0][1] = 4.0;
    truth[0][0][1][0] = 6.0;
    truth[0][0][1][1] = 8.0;
    // node 1: step 1 error 1, step 2 error 1000 (masked below)
    truth[0][1][0][0] = 1.0;
    truth[0][1][1][1] = 1000.0;
    mask[0][1][1] = 0.0;
  }
};

TEST(MaskedErrors, MaskedEntriesDoNotDiluteTheMean) {
  HandCase c;
  PredictionErrors e;
  e.add(c.predicted, c.truth, c.mask);
  // Valid: 5, 10, 1 -> ADE 16 / 3, not 16 / 4 (dilution) nor (16 + 1000) / 4.
  EXPECT_DOUBLE_EQ(e.count(), 3.0);
  EXPECT_NEAR(e.ade(), 16.0 / 3.0, 1e-9);
  // FDE: last step, valid only for node 0 -> 10 (not (10 + 0) / 2 = 5, nor (10 + 1000) / 2).
  EXPECT_NEAR(e.fde(), 10.0, 1e-9);
  const auto curve = e.curve();
  ASSERT_EQ(curve.size(), 2u);
  EXPECT_NEAR(curve[0], 3.0, 1e-9);  // (5 + 1) / 2
  EXPECT_NEAR(curve[1], 10.0, 1e-9);
  EXPECT_NEAR(masked_ade(c.predicted, c.truth, c.mask), 16.0 / 3.0, 1e-9);
}

TEST(MaskedErrors, NonFiniteValuesUnderTheMaskAreIgnored) {
  HandCase c;
  c.truth[0][1][1][0] = std::numeric_limits<float>::quiet_NaN();
  c.predicted[0][1][1][1] = std::numeric_limits<float>::infinity();
  PredictionErrors e;
  e.add(c.predicted, c.truth, c.mask);
  EXPECT_NEAR(e.ade(), 16.0 / 3.0, 1e-9);
  EXPECT_NEAR(e.fde(), 10.0, 1e-9);
}

TEST(MaskedErrors, AccumulatesOverBatchesByCountNotByBatch) {
  HandCase c;
  // Batch 2: one valid entry, error 2 at step 1.
  torch::Tensor p2 = torch::zeros({1, 1, 2, 2}), t2 = torch::zeros({1, 1, 2, 2});
  t2[0][0][0][1] = 2.0;
  torch::Tensor m2 = torch::zeros({1, 1, 2});
  m2[0][0][0] = 1.0;
  PredictionErrors a, b;
  a.add(c.predicted, c.truth, c.mask);
  b.add(p2, t2, m2);
  a.merge(b);
  EXPECT_NEAR(a.ade(), 18.0 / 4.0, 1e-9);  // (5 + 10 + 1 + 2) / 4, not the mean of batch means
  EXPECT_NEAR(a.fde(), 10.0, 1e-9);
  PredictionErrors both;  // add() twice into one accumulator = merge of two
  both.add(c.predicted, c.truth, c.mask);
  both.add(p2, t2, m2);
  EXPECT_NEAR(both.ade(), a.ade(), 1e-12);
}

TEST(MaskedErrors, NothingValidGivesZeroAndShapesAreChecked) {
  PredictionErrors e;
  e.add(torch::ones({2, 3, 4, 2}), torch::zeros({2, 3, 4, 2}), torch::zeros({2, 3, 4}));
  EXPECT_EQ(e.count(), 0.0);
  EXPECT_EQ(e.ade(), 0.0);
  EXPECT_EQ(e.fde(), 0.0);
  EXPECT_THROW(e.add(torch::ones({2, 3, 4, 2}), torch::zeros({2, 3, 5, 2}), torch::ones({2, 3, 4})),
               gin::Error);
}

TEST(ConstantVelocity, ExtrapolatesReferencePositionAndLastStep) {
  namespace gf = gin::features;
  gin::features::SocialGraphBatch g;
  const int64_t c = gf::kNodeChannels, h = 3, n = 3;
  g.nodes = torch::zeros({1, c, h, n});
  g.positions = torch::zeros({1, n, 2});
  g.positions[0][1][0] = 10.0;
  g.positions[0][1][1] = -2.0;
  // Node 1 moved by (2, 0.5) m over the last step of 0.5 s: 4 m/s and 1 m/s.
  g.nodes[0][gf::kChannelX][h - 2][1] = 8.0;
  g.nodes[0][gf::kChannelY][h - 2][1] = -2.5;
  g.nodes[0][gf::kChannelX][h - 1][1] = 10.0;
  g.nodes[0][gf::kChannelY][h - 1][1] = -2.0;
  g.nodes[0][gf::kChannelX][0][1] = 100.0;      // an older frame: not used
  g.nodes[0][gf::kChannelVx][h - 1][1] = 50.0;  // a relative velocity: not a vehicle's own
  for (int64_t t = 0; t < h; ++t) g.nodes[0][gf::kChannelMask][t][1] = 1.0;
  // Node 2 appears at the reference only: it stands.
  g.positions[0][2][0] = 5.0;
  g.nodes[0][gf::kChannelX][h - 1][2] = 5.0;
  g.nodes[0][gf::kChannelMask][h - 1][2] = 1.0;
  const auto p = constant_velocity_prediction(g, 3, 0.5);
  ASSERT_EQ(p.sizes(), (std::vector<int64_t>{1, n, 3, 2}));
  for (int k = 0; k < 3; ++k) {
    EXPECT_FLOAT_EQ(p[0][1][k][0].item<float>(), 10.0f + 4.0f * 0.5f * (k + 1));
    EXPECT_FLOAT_EQ(p[0][1][k][1].item<float>(), -2.0f + 1.0f * 0.5f * (k + 1));
    EXPECT_FLOAT_EQ(p[0][0][k][0].item<float>(), 0.0f);
    EXPECT_FLOAT_EQ(p[0][2][k][0].item<float>(), 5.0f);
  }
}

using gin_test::moving_at;

/// An episode of `frames` frames at dt: the ego along +x at 5 m/s, vehicle 1 at constant
/// velocity, vehicle 2 on a circle of radius `radius` (omitted when radius <= 0).
DemonstrationEpisode synthetic_episode(int frames, double dt, double speed1, double radius,
                                       double phase) {
  DemonstrationEpisode e;
  e.success = true;
  e.reason = gin::EndReason::goal;
  for (int t = 0; t < frames; ++t) {
    gin::Frame f;
    f.time = t * dt;
    f.ego = moving_at(0, 5.0 * f.time, 0.0, 5.0, 0.0);
    f.agents.push_back(moving_at(1, 8.0 + speed1 * f.time, 3.5, speed1, 0.0));
    if (radius > 0.0) {
      const double w = 4.0 / radius, a = phase + w * f.time;
      f.agents.push_back(moving_at(2, 5.0 * f.time + radius * std::cos(a),
                                   -6.0 + radius * std::sin(a), 5.0 - 4.0 * std::sin(a),
                                   4.0 * std::cos(a)));
    }
    e.frames.push_back(f);
  }
  return e;
}

gin::FeatureOptions small_features() {
  gin::FeatureOptions f;
  f.nodes = 4;
  f.history = 4;
  f.horizon = 3;
  return f;
}

TEST(PredictionDataset, SamplesEveryFrameWithAFutureAndPadsTheEnds) {
  auto set = std::make_shared<DemonstrationSet>();
  set->dt = 0.1;
  set->episodes.push_back(synthetic_episode(10, 0.1, 3.0, 0.0, 0.0));
  set->episodes.push_back(synthetic_episode(6, 0.1, 2.0, 0.0, 0.0));
  const PredictionDataset all(set, small_features());
  EXPECT_EQ(all.size(), 9u + 5u);
  const PredictionDataset strided(set, small_features(), {0}, 4);
  EXPECT_EQ(strided.size(), 3u);  // t = 0, 4, 8
  // The last sample of episode 1 (t = 4) has one real future frame of three.
  const auto g = all.batch({all.size() - 1});
  EXPECT_FLOAT_EQ(g.future_mask[0][1].sum().item<float>(), 1.0f);
  // The first sample (t = 0) has one real history frame of four.
  const auto g0 = all.batch({0});
  EXPECT_FLOAT_EQ(g0.mask[0].select(1, 0).sum().item<float>(), 1.0f);
}

TEST(PredictionDataset, ConstantVelocityIsExactOnConstantVelocityTraffic) {
  auto set = std::make_shared<DemonstrationSet>();
  set->dt = 0.1;
  set->episodes.push_back(synthetic_episode(30, 0.1, 3.0, 0.0, 0.0));
  const PredictionDataset data(set, small_features());
  gin::ModelOptions model;
  model.channels = 8;
  model.blocks = 1;
  model.temporal_kernel = 3;
  model.gru_layers = 1;
  model.gru_hidden = 8;
  Predictor predictor(model, small_features(), 1);
  const auto e = evaluate_predictor(predictor, data, 7);
  EXPECT_EQ(e.samples, 29);
  // Valid node-steps: 2 nodes x 3 steps for t <= 26, then 2 x (2, 1) at t = 27, 28.
  EXPECT_DOUBLE_EQ(e.model.count(), 2.0 * (27 * 3 + 2 + 1));
  // Exact but for the first sample, whose one frame gives no velocity (it predicts standing):
  // 2 nodes x 3 steps of 0.3 k m out of 168 node-steps.
  EXPECT_LT(e.constant_velocity.ade(), 0.05);
  EXPECT_LT(e.constant_velocity.fde(), 0.06);
  EXPECT_GT(e.model.ade(), 10 * e.constant_velocity.ade());  // an untrained network is not exact
}

TEST(Demonstrations, RoundTripAndCorruptFiles) {
  DemonstrationSet set;
  set.dt = 0.05;
  set.episodes.push_back(synthetic_episode(5, 0.05, 3.0, 4.0, 0.3));
  set.episodes.push_back(synthetic_episode(3, 0.05, 1.0, 0.0, 0.0));
  set.episodes[1].success = false;
  set.episodes[1].collision = true;
  set.episodes[1].reason = gin::EndReason::collision;
  set.episodes[1].seed = 77;
  set.episodes[1].episode_return = -3.25;
  set.episodes[1].cost = 12.5;
  set.episodes[1].distance = 41.0;
  const std::string path = ::testing::TempDir() + "demo_roundtrip.bin";
  write_demonstrations(path, set);
  const DemonstrationSet back = read_demonstrations(path);
  EXPECT_DOUBLE_EQ(back.dt, 0.05);
  ASSERT_EQ(back.episodes.size(), 2u);
  EXPECT_EQ(back.frame_count(), 8);
  const auto& e = back.episodes[1];
  EXPECT_FALSE(e.success);
  EXPECT_TRUE(e.collision);
  EXPECT_EQ(e.reason, gin::EndReason::collision);
  EXPECT_EQ(e.seed, 77u);
  EXPECT_DOUBLE_EQ(e.episode_return, -3.25);
  EXPECT_DOUBLE_EQ(e.cost, 12.5);
  EXPECT_DOUBLE_EQ(e.distance, 41.0);
  const auto& f = back.episodes[0].frames[4];
  const auto& g = set.episodes[0].frames[4];
  EXPECT_DOUBLE_EQ(f.time, g.time);
  ASSERT_EQ(f.agents.size(), 2u);
  EXPECT_EQ(f.agents[1].id, 2);
  EXPECT_FLOAT_EQ(static_cast<float>(f.agents[1].x), static_cast<float>(g.agents[1].x));
  EXPECT_FLOAT_EQ(static_cast<float>(f.agents[1].vy), static_cast<float>(g.agents[1].vy));
  // Truncated, foreign and missing files are clear DataErrors.
  const std::string bytes = [&] {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  const std::string cut = ::testing::TempDir() + "demo_cut.bin";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() - 7);
  EXPECT_THROW(read_demonstrations(cut), gin::DataError);
  const std::string foreign = ::testing::TempDir() + "demo_foreign.bin";
  std::ofstream(foreign, std::ios::binary) << "hello world, not a demo";
  try {
    read_demonstrations(foreign);
    FAIL() << "no error";
  } catch (const gin::DataError& err) {
    EXPECT_NE(std::string(err.what()).find("not a gin demonstration file"), std::string::npos);
  }
  EXPECT_THROW(read_demonstrations(::testing::TempDir() + "no_such_demo.bin"), gin::DataError);
  // A reason this build does not know is refused by name.
  std::string renamed = bytes;
  const std::size_t at = renamed.find("collision");
  ASSERT_NE(at, std::string::npos);
  renamed.replace(at, 9, "collisiox");
  const std::string unknown = ::testing::TempDir() + "demo_unknown_reason.bin";
  std::ofstream(unknown, std::ios::binary) << renamed;
  try {
    read_demonstrations(unknown);
    FAIL() << "no error";
  } catch (const gin::DataError& err) {
    EXPECT_NE(std::string(err.what()).find("episode 1: unknown end reason 'collisiox'"),
              std::string::npos)
        << err.what();
  }
}

gin::ModelOptions tiny_model(const std::string& encoder) {
  gin::ModelOptions m;
  m.encoder = gin::config::named<gin::EncoderKind>(encoder);
  m.channels = 16;
  m.blocks = 1;
  m.temporal_kernel = 3;
  m.gru_layers = 1;
  m.gru_hidden = 16;
  m.decoder_dropout = 0.0;
  return m;
}

/// Vehicle 2 on circles of 3 to 6.5 m at 4 m/s (0.6 to 1.3 rad/s): over a 1 s horizon
/// constant velocity misses it by up to about 2.5 m (over 0.3 s by a few centimetres).
std::shared_ptr<DemonstrationSet> turning_set(int episodes) {
  auto set = std::make_shared<DemonstrationSet>();
  set->dt = 0.1;
  for (int k = 0; k < episodes; ++k)
    set->episodes.push_back(synthetic_episode(40, 0.1, 2.0 + 0.3 * k, 3.0 + 0.5 * k, 0.7 * k));
  return set;
}

/// H 6, T 10 (1 s at 0.1 s): long enough that turning is not constant velocity.
gin::FeatureOptions turning_features() {
  gin::FeatureOptions f = small_features();
  f.history = 6;
  f.horizon = 10;
  return f;
}

TEST(PredictorTraining, EarlyStopsWhenValidationAdeDoesNotImprove) {
  auto set = turning_set(3);
  const PredictionDataset train(set, small_features(), {0, 1}, 4);
  const PredictionDataset val(set, small_features(), {2}, 4);
  Predictor predictor(tiny_model("vgru"), small_features(), 3);
  PredictorTrainingOptions o;
  o.epochs = 10;
  o.patience = 2;
  o.lr = 1e-30;  // Adam steps far below float resolution: parameters and val ADE never change
  const auto r = train_predictor(predictor, train, val, o);
  EXPECT_EQ(r.epochs.size(), 3u);
  EXPECT_TRUE(r.early_stopped);
  EXPECT_EQ(r.best_epoch, 1);
  EXPECT_TRUE(r.epochs[0].best);
  EXPECT_FALSE(r.epochs[1].best);
}

TEST(PredictorLearning, OfflineTrainingBeatsItsStartAndKeepsTheBestCheckpoint) {
  // Budget: 200 epochs over 6 short synthetic episodes with a vehicle on tight circles (about
  // 3 s each). Thresholds: the best validation ADE is under half the untrained one and under
  // 0.85 x constant velocity's (measured 0.108 / 0.110 m vs 0.152 m over a 1 s horizon); the
  // best checkpoint reloads to it.
  for (const std::string kind : {"social", "vgru"}) {
    SCOPED_TRACE(kind);
    auto set = turning_set(8);
    const PredictionDataset train(set, turning_features(), {0, 1, 2, 3, 4, 5}, 1);
    const PredictionDataset val(set, turning_features(), {6, 7}, 1);
    Predictor predictor(tiny_model(kind), turning_features(), 5);
    const double before = evaluate_predictor(predictor, val, 64).model.ade();
    PredictorTrainingOptions o;
    o.epochs = 200;
    o.patience = 200;
    o.batch_size = 32;
    o.lr = 3e-3;
    o.best_checkpoint = ::testing::TempDir() + "pretrain_best_" + kind + ".pt";
    o.last_checkpoint = ::testing::TempDir() + "pretrain_last_" + kind + ".pt";
    const auto r = train_predictor(predictor, train, val, o);
    ASSERT_FALSE(r.epochs.empty());
    EXPECT_LT(r.best_val_ade, 0.5 * before) << "untrained ADE " << before;
    const double cv_ade = evaluate_predictor(predictor, val, 64).constant_velocity.ade();
    std::printf(
        "[ learning ] offline %s predictor: val ADE %.3f -> %.3f m, constant velocity %.3f m\n",
        kind.c_str(), before, r.best_val_ade, cv_ade);
    EXPECT_LT(r.best_val_ade, 0.85 * cv_ade);
    double min_ade = 1e9;
    for (const auto& e : r.epochs) min_ade = std::min(min_ade, e.val_ade);
    EXPECT_DOUBLE_EQ(r.best_val_ade, min_ade);
    // The predictor holds the best epoch; so does the best checkpoint file.
    EXPECT_NEAR(evaluate_predictor(predictor, val, 64).model.ade(), r.best_val_ade, 1e-6);
    Predictor reloaded(tiny_model(kind), small_features(), 99);
    reloaded.load(o.best_checkpoint);
    EXPECT_NEAR(evaluate_predictor(reloaded, val, 64).model.ade(), r.best_val_ade, 1e-6);
    EXPECT_TRUE(std::filesystem::exists(o.last_checkpoint));
    // A file of the other encoder kind is refused with a clear message.
    Predictor other(tiny_model(kind == "social" ? "vgru" : "social"), small_features(), 1);
    EXPECT_THROW(other.load(o.best_checkpoint), gin::CheckpointError);
  }
}

TEST(PredictorTraining, GinStartsFromAPretrainedPredictorFile) {
  Predictor pretrained(tiny_model("social"), small_features(), 42);
  const std::string file = ::testing::TempDir() + "pretrained_for_gin.pt";
  pretrained.save(file);
  gin::Config c;
  c.algo.name = gin::AlgoKind::gin;
  c.model = tiny_model("social");
  c.model.fusion_dim = 16;
  c.model.actor_hidden = 16;
  c.model.critic_hidden = 16;
  c.features = small_features();
  c.train.replay_size = 100;
  c.model.pretrained_encoder = file;
  auto agent = make_agent(c);
  auto* gin = agent.get();
  ASSERT_NE(gin, nullptr);
  const auto a = pretrained.encoder->parameters();
  const auto b = gin->networks->encoder->parameters();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(torch::equal(a[i], b[i]));
  const auto da = pretrained.decoder->parameters();
  const auto db = gin->networks->decoder->parameters();
  for (std::size_t i = 0; i < da.size(); ++i) EXPECT_TRUE(torch::equal(da[i], db[i]));
  c.model.pretrained_encoder = ::testing::TempDir() + "missing_predictor.pt";
  EXPECT_THROW(make_agent(c), gin::CheckpointError);
}

}  // namespace
