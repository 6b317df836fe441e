// Every shipped experiment configuration builds its agent (no SUMO needed).
#include <gtest/gtest.h>

#include <filesystem>

#include "algos/agent.h"
#include "algos/wcsac.h"
#include "gin/config.h"

TEST(ShippedConfigs, EveryConfigBuildsItsAgent) {
  int count = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(GIN_SOURCE_DIR) +
                                                                     "/experiments/configs")) {
    if (e.path().extension() != ".yaml") continue;
    gin::Config config = gin::load_config(e.path().string());
    // The HMM encoder needs a fitted model file (gin pretrain); its agent is tested in test_algos.
    if (config.model.encoder == gin::EncoderKind::hmm) continue;
    config.train.replay_size = 100;  // the agent allocates its replay; keep the test small
    std::unique_ptr<gin::algos::Wcsac> agent;
    EXPECT_NO_THROW(agent = gin::algos::make_agent(config)) << e.path();
    if (agent) EXPECT_EQ(agent->name(), gin::config::name_of(config.algo.name)) << e.path();
    ++count;
  }
  EXPECT_GE(count, 13);
}
