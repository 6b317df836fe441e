// gin collect, gin pretrain and gin predict-eval end to end on the tiny configuration, in SUMO.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "algos/demonstrations.h"
#include "gin_process.h"

namespace {

using gin_test::fresh_dir;
using gin_test::kTiny;
using gin_test::Result;
using gin_test::run_gin;

TEST(Collect, NeedsExactlyOneOfEpisodesOrSuccesses) {
  const Result both = run_gin("collect " + kTiny + " --episodes 2 --successes 2 --out x.bin");
  EXPECT_EQ(both.code, 64) << both.output;
  const Result none = run_gin("collect " + kTiny + " --out x.bin");
  EXPECT_EQ(none.code, 64) << none.output;
}

TEST(CollectSumo, WritesEpisodesWithFramesAndOutcomes) {
  const std::string dir = fresh_dir("collect_sumo");
  const std::string file = dir + "/demo.bin";
  const Result r = run_gin("collect " + kTiny + " --episodes 2 --out " + file);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote " + file + ": episodes=2"), std::string::npos) << r.output;
  const auto set = gin::algos::read_demonstrations(file);
  EXPECT_DOUBLE_EQ(set.dt, 0.1);  // tiny_gin.yaml env.dt
  ASSERT_EQ(set.episodes.size(), 2u);
  for (const auto& e : set.episodes) {
    ASSERT_GE(e.frames.size(), 2u);
    EXPECT_NE(e.reason, gin::EndReason::none);
    EXPECT_EQ(e.success, e.reason == gin::EndReason::goal);
    EXPECT_EQ(e.collision, e.reason == gin::EndReason::collision);
    // max_episode_seconds 8 at dt 0.1: at most 80 steps, so at most 81 frames.
    EXPECT_LE(e.frames.size(), 81u);
    EXPECT_DOUBLE_EQ(e.frames[0].time, 0.0);
    EXPECT_NEAR(e.frames[1].time - e.frames[0].time, 0.1, 1e-9);
    EXPECT_EQ(e.frames[0].ego.id, 0);
  }
  EXPECT_NE(set.episodes[0].seed, set.episodes[1].seed);
  // Same seed, same file content.
  const std::string again = dir + "/demo2.bin";
  ASSERT_EQ(run_gin("collect " + kTiny + " --episodes 2 --out " + again).code, 0);
  EXPECT_EQ(gin_test::read_text(file), gin_test::read_text(again));
}

TEST(CollectSumo, PretrainAndPredictEvalRunOnCollectedData) {
  const std::string dir = fresh_dir("pretrain_sumo");
  const std::string file = dir + "/demo.bin";
  ASSERT_EQ(run_gin("collect " + kTiny + " --episodes 3 --out " + file).code, 0);
  const std::string common = " --set pretrain.train_data=" + file +
                             " --set pretrain.test_data=" + file +
                             " --set pretrain.successes_only=false --set pretrain.epochs=2"
                             " --set pretrain.batch_size=16";
  for (const std::string encoder : {"social", "vgru"}) {
    SCOPED_TRACE(encoder);
    const std::string run = dir + "/run-" + encoder;
    const Result p = run_gin("pretrain " + kTiny + common + " --set model.encoder=" + encoder +
                             " --run-dir " + run);
    ASSERT_EQ(p.code, 0) << p.output;
    for (const char* f : {"config.yaml", "log.txt", "pretrain.csv", "predict_eval.json",
                          "checkpoints/predictor_best.pt", "checkpoints/predictor_last.pt"})
      EXPECT_TRUE(std::filesystem::exists(run + "/" + f)) << f;
    EXPECT_NE(p.output.find("constant velocity"), std::string::npos) << p.output;
    const Result e =
        run_gin("predict-eval " + run + " --data " + file + " --out " + run + "/e.json");
    ASSERT_EQ(e.code, 0) << e.output;
    EXPECT_NE(e.output.find("ADE"), std::string::npos) << e.output;
    const std::string json = gin_test::read_text(run + "/e.json");
    EXPECT_NE(json.find("\"constant_velocity\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"curve\""), std::string::npos) << json;
    // The predictor file alone works too (config.yaml is found two folders up).
    const Result f = run_gin("predict-eval " + run + "/checkpoints/predictor_best.pt --data " +
                             file + " --out " + run + "/f.json");
    EXPECT_EQ(f.code, 0) << f.output;
  }
  const std::string hmm_run = dir + "/run-hmm";
  const Result h =
      run_gin("pretrain " + kTiny + common +
              " --set model.encoder=hmm --set pretrain.hmm_iterations=20 --run-dir " + hmm_run);
  ASSERT_EQ(h.code, 0) << h.output;
  EXPECT_TRUE(std::filesystem::exists(hmm_run + "/checkpoints/hmm.txt"));
  EXPECT_TRUE(std::filesystem::exists(hmm_run + "/hmm_fit.csv"));
  // A run without a predictor is refused with a usage error.
  const Result bad = run_gin("predict-eval " + hmm_run + " --data " + file);
  EXPECT_NE(bad.code, 0) << bad.output;
}

}  // namespace
