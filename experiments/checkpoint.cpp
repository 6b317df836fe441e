#include "experiments/checkpoint.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "algos/agent.h"
#include "algos/wcsac.h"
#include "gin/error.h"
#include "gin/fault.h"
#include "gin/io/atomic_file.h"
#include "gin/seed.h"

namespace gin::experiments {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kChecksumLineMin = 19;  // 16 hex digits, two spaces, a name
constexpr std::size_t kChecksumHexDigits = 16;

std::string checksum_hex(const std::string& path) {
  char hex[20];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(fnv1a64(io::read_file(path))));
  return hex;
}

/// fsyncs every file of a checkpoint folder before it is renamed into place.
void sync_tree(const std::string& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    io::sync_file(e.path().string());
  }
  io::sync_directory(dir);
}

void write_checkpoint_files(const std::string& tmp, const algos::Wcsac& agent,
                            const RunnerState& state, bool with_replay) {
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  agent.save(tmp, with_replay);
  fault::point("checkpoint.agent_written");
  {
    // torch's global CPU generator (anything that does not use the agent's own generators).
    auto generator = at::detail::getDefaultCPUGenerator();
    std::lock_guard<std::mutex> lock(generator.mutex());
    torch::save(generator.get_state(), tmp + "/torch_rng.pt");
  }
  // Checksums of every file, so that a corrupted (not only truncated) checkpoint is refused.
  std::string sums;
  for (const auto& e : fs::directory_iterator(tmp)) {
    if (!e.is_regular_file()) continue;
    sums += checksum_hex(e.path().string()) + "  " + e.path().filename().string() + "\n";
  }
  io::write_file_atomic(tmp + "/checksums.txt", sums);
  fault::point("checkpoint.checksums_written");
  io::write_file_atomic(tmp + "/runner.yaml", runner_state_to_yaml(state));
  fault::point("checkpoint.runner_written");
  sync_tree(tmp);
}

}  // namespace

void write_checkpoint(const std::string& dir, const algos::Wcsac& agent, const RunnerState& state,
                      bool with_replay) {
  // The fault points (gin/fault.h) mark each step where a kill could tear the checkpoint; the
  // reliability test kills the process at every one of them.
  fault::point("checkpoint.begin");
  const std::string tmp = dir + ".tmp";
  try {
    write_checkpoint_files(tmp, agent, state, with_replay);
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw CheckpointError("checkpoint " + dir + " at step " + std::to_string(state.step) +
                          " could not be written (" + e.what() +
                          "); the previous checkpoint is kept");
  }
  // Swap: dir -> dir.old, tmp -> dir, drop dir.old. A crash at any point leaves either dir or
  // dir.old complete (resolve_checkpoint_dir() picks it up).
  const std::string old = dir + ".old";
  if (fs::exists(dir)) {
    fs::remove_all(old);
    fs::rename(dir, old);
  }
  // else dir.old, if there, is the only complete copy (a crash during the last swap, resumed
  // from dir.old): it stays until tmp is in place.
  fault::point("checkpoint.old_moved");
  fs::rename(tmp, dir);
  fault::point("checkpoint.tmp_renamed");
  io::sync_directory(fs::path(dir).parent_path().string());
  fault::point("checkpoint.old_removing");
  fs::remove_all(old);
  fault::point("checkpoint.done");
}

RunnerState read_checkpoint(const std::string& dir, algos::Wcsac& agent) {
  verify_checkpoint(dir);
  RunnerState state =
      runner_state_from_yaml(io::read_file(dir + "/runner.yaml"), dir + "/runner.yaml");
  agent.load(dir);
  if (fs::exists(dir + "/torch_rng.pt")) {
    torch::Tensor rng;
    torch::load(rng, dir + "/torch_rng.pt");
    auto generator = at::detail::getDefaultCPUGenerator();
    std::lock_guard<std::mutex> lock(generator.mutex());
    generator.set_state(rng);
  }
  if (agent.env_steps() != state.step)
    throw CheckpointError(dir + ": agent has " + std::to_string(agent.env_steps()) +
                          " env steps but the runner state says " + std::to_string(state.step));
  return state;
}

void verify_checkpoint(const std::string& dir) {
  const std::string list = dir + "/checksums.txt";
  if (!fs::exists(list)) throw CheckpointError(dir + ": incomplete checkpoint (no checksums.txt)");
  std::istringstream lines(io::read_file(list));
  for (std::string line; std::getline(lines, line);) {
    if (line.size() < kChecksumLineMin) continue;
    const std::string expected = line.substr(0, kChecksumHexDigits);
    const std::string path = dir + "/" + line.substr(kChecksumHexDigits + 2);
    if (!fs::exists(path)) throw CheckpointError(path + ": missing from the checkpoint");
    if (expected != checksum_hex(path))
      throw CheckpointError(path + ": checksum mismatch (the file is corrupted or truncated)");
  }
}

std::string resolve_checkpoint_dir(const std::string& dir) {
  if (fs::exists(fs::path(dir) / "runner.yaml")) return dir;
  const std::string old = dir + ".old";
  if (fs::exists(fs::path(old) / "runner.yaml")) return old;  // crash during the swap
  return {};
}

std::string runner_state_to_yaml(const RunnerState& s) {
  std::ostringstream os;
  os.precision(17);
  os << "step: " << s.step << "\nepisode: " << s.episode << "\ntrain_rows: " << s.train_rows
     << "\neval_rows: " << s.eval_rows << "\nnext_eval: " << s.next_eval
     << "\nnext_checkpoint: " << s.next_checkpoint << "\nbest_success: " << s.best_success
     << "\nbest_distance: " << s.best_distance << "\nsim_faults: " << s.sim_faults
     << "\nnext_episode: " << s.next_episode << "\nenv_episodes: [";
  for (std::size_t i = 0; i < s.env_episodes.size(); ++i)
    os << (i ? ", " : "") << s.env_episodes[i];
  os << "]\n";
  return os.str();
}

RunnerState runner_state_from_yaml(const std::string& text, const std::string& source) {
  try {
    const YAML::Node n = YAML::Load(text);
    RunnerState s;
    s.step = n["step"].as<long>();
    s.episode = n["episode"].as<long>();
    s.train_rows = n["train_rows"].as<long>();
    s.eval_rows = n["eval_rows"].as<long>();
    s.next_eval = n["next_eval"].as<long>();
    s.next_checkpoint = n["next_checkpoint"].as<long>();
    s.best_success = n["best_success"].as<double>();
    s.best_distance = n["best_distance"].as<double>();
    s.sim_faults = n["sim_faults"].as<long>();
    // Checkpoints written before train.envs: one environment, running episode `episode`.
    s.next_episode = n["next_episode"] ? n["next_episode"].as<long>() : s.episode;
    if (n["env_episodes"]) s.env_episodes = n["env_episodes"].as<std::vector<long>>();
    return s;
  } catch (const YAML::Exception& e) {
    throw CheckpointError(source + ": corrupted runner state: " + e.msg);
  }
}

}  // namespace gin::experiments
