// `gin sweep CONFIG --seeds 1,2,3 [--jobs J] [--set k=v]... [--out-dir DIR] [--resume]`:
// one `gin train` process per seed (libsumo allows one simulation per process), J at a time.
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "experiments/child_process.h"
#include "experiments/cli.h"
#include "experiments/commands/commands.h"
#include "gin/config.h"
#include "gin/error.h"

namespace gin::experiments {
namespace {

struct SweepArgs {
  ConfigArgs config;
  std::string seeds;
  int jobs = 1;
  std::string out_dir;
  bool resume = false;
  int restarts = 0;
};

std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || item[0] == '-')
      throw UsageError("--seeds: '" + item +
                       "' is not a non-negative integer (expected e.g. 1,2,3)");
    seeds.push_back(v);
  }
  if (seeds.empty()) throw UsageError("--seeds: expected a comma-separated list, e.g. 1,2,3");
  return seeds;
}

void run_sweep(const SweepArgs& a) {
  // Validate once here so that a bad config fails fast instead of once per seed.
  const Config config = load_config(a.config.path, a.config.overrides);
  const auto seeds = parse_seeds(a.seeds);
  if (a.jobs < 1) throw UsageError("--jobs must be at least 1");
  const std::string out = a.out_dir.empty()
                              ? "runs/sweep-" + config.method_label() + "-" +
                                    std::filesystem::path(a.config.path).stem().string()
                              : a.out_dir;
  std::filesystem::create_directories(out);

  std::map<pid_t, std::uint64_t> running;
  std::map<std::uint64_t, int> exit_codes;
  std::size_t next = 0;
  auto wait_one = [&]() {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid <= 0) return;
    const auto it = running.find(pid);
    if (it == running.end()) return;
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    exit_codes[it->second] = code;
    if (code == 0)
      spdlog::info("sweep: seed {} finished", it->second);
    else
      spdlog::error("sweep: seed {} failed with exit code {} (see {}/seed_{}.log)", it->second,
                    code, out, it->second);
    running.erase(it);
  };
  while (next < seeds.size() || !running.empty()) {
    while (next < seeds.size() && static_cast<int>(running.size()) < a.jobs) {
      const std::uint64_t seed = seeds[next++];
      const std::string run_dir = out + "/seed_" + std::to_string(seed);
      std::vector<std::string> argv{"gin",
                                    "train",
                                    a.config.path,
                                    "--run-dir",
                                    run_dir,
                                    "--set",
                                    "seed=" + std::to_string(seed)};
      for (const auto& o : a.config.overrides) {
        argv.push_back("--set");
        argv.push_back(o);
      }
      if (a.resume && std::filesystem::exists(run_dir)) argv.push_back("--resume");
      if (a.restarts > 0) {
        argv.push_back("--restarts");
        argv.push_back(std::to_string(a.restarts));
      }
      ChildOptions child;
      child.log_path = out + "/seed_" + std::to_string(seed) + ".log";
      const pid_t pid = spawn_self(argv, child);
      running[pid] = seed;
      spdlog::info("sweep: seed {} started (pid {}) -> {}", seed, pid, run_dir);
    }
    wait_one();
  }
  std::vector<std::string> failed;
  for (const auto& [seed, code] : exit_codes)
    if (code != 0) failed.push_back(std::to_string(seed) + " (exit " + std::to_string(code) + ")");
  spdlog::info("sweep: {} of {} seeds finished; runs in {}", seeds.size() - failed.size(),
               seeds.size(), out);
  if (!failed.empty()) {
    std::string list;
    for (const auto& f : failed) list += (list.empty() ? "" : ", ") + f;
    throw Error("sweep: seeds failed: " + list + "; logs in " + out);
  }
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand("sweep", "one training run per seed, J processes at a time");
  add_config_args(*cmd, args->config);
  cmd->add_option("--seeds", args->seeds, "comma-separated seeds, e.g. 1,2,3,4,5")->required();
  cmd->add_option("--jobs", args->jobs, "processes at a time")->capture_default_str();
  cmd->add_option("--out-dir", args->out_dir,
                  "parent of the run directories (default runs/sweep-METHOD-CONFIG)");
  cmd->add_flag("--resume", args->resume, "resume seeds whose run directory exists");
  cmd->add_option("--restarts", args->restarts,
                  "per seed: restart a crashed training process from its latest checkpoint, at "
                  "most N times (gin train --restarts)")
      ->check(CLI::Range(0, 1000));
  cmd->callback([args]() {
    setup_logging(LogLevel::info);
    run_sweep(*args);
  });
}

}  // namespace gin::experiments
