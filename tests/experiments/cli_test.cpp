#include <gtest/gtest.h>

#include <algorithm>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>

#include "gin_process.h"

namespace {

using gin_test::Result;
using gin_test::run_gin;
using gin_test::write_temp;

TEST(Cli, HelpListsTheCommands) {
  const Result r = run_gin("--help");
  EXPECT_EQ(r.code, 0) << r.output;
  for (const char* cmd : {"train", "eval", "export", "rollout", "collect", "sweep", "table", "plot",
                          "render", "config"})
    EXPECT_NE(r.output.find(cmd), std::string::npos) << cmd << "\n" << r.output;
}

TEST(Cli, CommandHelpWorks) {
  const Result r = run_gin("config --help");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("--set"), std::string::npos) << r.output;
}

TEST(Cli, NoCommandIsAUsageError) {
  EXPECT_EQ(run_gin("").code, 64);
  const Result r = run_gin("frobnicate");
  EXPECT_EQ(r.code, 64);
  // One line naming the word and the commands there are.
  EXPECT_NE(r.output.find("unknown command 'frobnicate'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("train"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rollout"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

TEST(Cli, ConfigPrintsTheResolvedYaml) {
  const std::string path = write_temp("cli_ok.yaml", "env:\n  dt: 0.05\n");
  const Result r = run_gin("config " + path + " --set seed=5");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("seed: 5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dt: 0.05"), std::string::npos) << r.output;
}

TEST(Cli, BadConfigIsOneLineAndExitTwo) {
  const std::string path = write_temp("cli_bad.yaml", "env:\n  dtt: 0.05\n");
  const Result r = run_gin("config " + path);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(r.output,
            "gin: error: " + path + ":2: unknown key 'env.dtt' (did you mean 'env.dt'?)\n");
}

TEST(Cli, ConfigRejectsWhatTrainWouldReject) {
  // A rule between sections (algo.name sac takes the single-frame state) is checked when the
  // file is read: gin config fails as gin train would, in one line naming the --set.
  const std::string path = std::string(GIN_SOURCE_DIR) + "/experiments/configs/sac.yaml";
  const Result r = run_gin("config " + path + " --set model.encoder=social");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(r.output,
            "gin: error: --set model.encoder=social: model.encoder: 'social' is not "
            "allowed with algo.name sac (the single-frame state): allowed: none; for a "
            "social context use algo.name gin with algo.cost_constraint false\n");
  EXPECT_EQ(run_gin("config " + path).code, 0);
}

TEST(Cli, MissingConfigNamesThePath) {
  const Result r = run_gin("config /no/such/file.yaml");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("/no/such/file.yaml"), std::string::npos) << r.output;
}

}  // namespace
