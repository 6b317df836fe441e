#include <gtest/gtest.h>

#include <filesystem>

#include "gin/error.h"
#include "gin/io/atomic_file.h"
#include "gin/metrics.h"

TEST(Metrics, AggregateByHand) {
  std::vector<gin::EpisodeSummary> eps(3);
  eps[0] = {10.0, 0.0, 200.0, 100, true, false, gin::EndReason::goal, {}};
  eps[1] = {-2.0, 30.0, 50.0, 40, false, true, gin::EndReason::collision, {}};
  eps[2] = {4.0, 0.0, 120.0, 300, false, false, gin::EndReason::time_limit, {}};
  const auto m = gin::aggregate(eps);
  EXPECT_EQ(m.episodes, 3);
  EXPECT_DOUBLE_EQ(m.episode_return.mean, 4.0);
  EXPECT_NEAR(m.episode_return.std, std::sqrt((36.0 + 36.0 + 0.0) / 3.0), 1e-12);
  EXPECT_NEAR(m.success_rate.mean, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.collision_rate.mean, 1.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.cost.mean, 10.0);
  EXPECT_NEAR(m.survival_step.mean, 440.0 / 3.0, 1e-12);
  // success step averages the successful episodes only
  EXPECT_DOUBLE_EQ(m.success_step.mean, 100.0);
  EXPECT_EQ(m.success_step.count, 1);
}

TEST(Metrics, CollisionsAreCountedByWhereTheOtherVehicleWas) {
  EXPECT_EQ(gin::collision_side(5.0, 1.0), "front");
  EXPECT_EQ(gin::collision_side(-5.0, -1.0), "rear");
  EXPECT_EQ(gin::collision_side(1.0, 3.0), "left");
  EXPECT_EQ(gin::collision_side(-1.0, -3.0), "right");
  std::vector<gin::EpisodeSummary> eps(5);
  eps[0].collision = true;
  eps[0].collision_detail.side = "front";
  eps[0].collision_detail.ego_speed = 9.0;
  eps[0].collision_detail.other_speed = 1.0;
  eps[1].collision = true;
  eps[1].collision_detail.side = "front";
  eps[1].collision_detail.ego_speed = 2.0;
  eps[1].collision_detail.other_speed = 5.0;
  eps[1].collision_detail.in_junction = true;
  eps[2].collision = true;
  eps[2].collision_detail.side = "rear";
  eps[2].collision_detail.ego_speed = 0.1;
  eps[3].collision = true;  // the other vehicle not observed
  eps[4].success = true;
  eps[4].collision_detail.side = "left";  // not a collision: not counted
  const gin::CollisionCounts c = gin::count_collisions(eps);
  EXPECT_EQ(c.total, 4);
  EXPECT_EQ(c.front, 2);
  EXPECT_EQ(c.ego_faster_into_front, 1);
  EXPECT_EQ(c.rear, 1);
  EXPECT_EQ(c.left, 0);
  EXPECT_EQ(c.unobserved, 1);
  EXPECT_EQ(c.ego_standing, 2);  // episodes 2 and 3 (speed 0)
  EXPECT_EQ(c.in_junction, 1);
  EXPECT_EQ(gin::format_collision_counts(c),
            "collisions=4 front=2 (ego faster 1) rear=1 left=0 right=0 unobserved=1 "
            "ego_standing=2 in_junction=1");
}

TEST(Metrics, EmptyAndJson) {
  const auto m = gin::aggregate({});
  EXPECT_EQ(m.episodes, 0);
  const std::string json = gin::metrics_to_json(m);
  EXPECT_NE(json.find("\"success_step\""), std::string::npos);
  EXPECT_NE(gin::format_metrics_line(m).find("success_rate=0.000+-0.000"), std::string::npos);
}

TEST(AtomicFile, WritesAndReplaces) {
  const std::string path = ::testing::TempDir() + "atomic_test.txt";
  gin::io::write_file_atomic(path, "first");
  EXPECT_EQ(gin::io::read_file(path), "first");
  gin::io::write_file_atomic(path, "second, longer");
  EXPECT_EQ(gin::io::read_file(path), "second, longer");
  // no temporary file is left behind
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(::testing::TempDir()))
    if (e.path().filename().string().find("atomic_test.txt.tmp") != std::string::npos) ++files;
  EXPECT_EQ(files, 0);
}

TEST(AtomicFile, FailureNamesThePathAndKeepsNothingHalfWritten) {
  EXPECT_THROW(gin::io::write_file_atomic("/nonexistent/dir/x.txt", "x"), gin::Error);
  try {
    gin::io::read_file("/nonexistent/dir/x.txt");
    FAIL();
  } catch (const gin::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.txt"), std::string::npos);
  }
}

TEST(Metrics, EndReasonNamesAreTheFileFormatsStrings) {
  using gin::EndReason;
  EXPECT_STREQ(gin::config::name_of(EndReason::none), "");
  EXPECT_STREQ(gin::config::name_of(EndReason::off_carriageway), "off_carriageway");
  EXPECT_STREQ(gin::config::name_of(EndReason::sim_error), "sim_error");
  for (const auto& [value, name] : gin::config::Names<EndReason>::entries)
    EXPECT_EQ(gin::config::named<EndReason>(name), value) << name;
  EXPECT_THROW(gin::config::named<EndReason>("crash"), std::invalid_argument);
}
