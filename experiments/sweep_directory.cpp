#include "experiments/sweep_directory.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "experiments/checkpoint.h"
#include "experiments/run_dir.h"
#include "gin/config.h"
#include "gin/error.h"
#include "gin/io/atomic_file.h"

namespace gin::experiments {
namespace {

namespace fs = std::filesystem;

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string join_seeds(const std::vector<std::uint64_t>& seeds) {
  std::string out;
  for (const auto s : seeds) out += (out.empty() ? "" : ",") + std::to_string(s);
  return out;
}

/// A YAML double-quoted scalar.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string manifest_yaml(const SweepManifest& m) {
  std::ostringstream out;
  out << "# gin sweep: task i trains seeds[i] into seed_S/ on sweep_config.yaml "
         "(docs/SCALING.md)\n";
  out << "seeds: [" << join_seeds(m.seeds) << "]\n";
  out << "restarts: " << m.restarts << "\n";
  out << "source: " << quoted(m.source) << "\n";
  out << "overrides: [";
  for (std::size_t i = 0; i < m.overrides.size(); ++i)
    out << (i ? ", " : "") << quoted(m.overrides[i]);
  out << "]\n";
  return out.str();
}

/// A word for the shell: single-quoted unless it is plain.
std::string shell_word(const std::string& text) {
  if (!text.empty() && text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                              "0123456789/._-+=:,@") == std::string::npos)
    return text;
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

SweepManifest read_manifest(const std::string& path) {
  SweepManifest m;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    m.seeds = root["seeds"].as<std::vector<std::uint64_t>>();
    m.restarts = root["restarts"].as<int>();
    m.source = root["source"].as<std::string>();
    m.overrides = root["overrides"].as<std::vector<std::string>>();
  } catch (const YAML::Exception& e) {
    throw DataError(path + ": not a sweep manifest: " + e.msg);
  }
  if (m.seeds.empty()) throw DataError(path + ": no seeds");
  return m;
}

/// Reads a non-negative integer environment variable; -1 when unset.
long environment_number(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return -1;
  char* end = nullptr;
  const long v = std::strtol(value, &end, 10);
  if (*end != '\0' || v < 0)
    throw Error(std::string(name) + "='" + value + "' is not a non-negative integer");
  return v;
}

}  // namespace

std::vector<std::uint64_t> parse_seed_list(const std::string& text) {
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
  for (std::size_t i = 0; i < seeds.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (seeds[i] == seeds[j])
        throw UsageError("--seeds: seed " + std::to_string(seeds[i]) + " is listed twice");
  return seeds;
}

SweepDirectory SweepDirectory::create(const std::string& root, const Config& config,
                                      const SweepManifest& manifest) {
  SweepDirectory sweep;
  sweep.root_ = root;
  sweep.manifest_ = manifest;
  sweep.total_steps_ = config.train.total_steps;
  sweep.method_ = config.method_label();
  const std::string config_text = to_yaml(config);
  if (fs::exists(sweep.manifest_path())) {
    const SweepManifest old = read_manifest(sweep.manifest_path());
    const std::string why = old.seeds != manifest.seeds ? "its seeds are " + join_seeds(old.seeds) +
                                                              ", not " + join_seeds(manifest.seeds)
                            : read_file(sweep.config_path()) != config_text
                                ? "its sweep_config.yaml differs from this configuration"
                                : "";
    if (!why.empty())
      throw UsageError(root + " holds another sweep (" + why +
                       "); use another --out-dir, or the same seeds and configuration");
  }
  fs::create_directories(root);
  io::write_file_atomic(sweep.config_path(), config_text);
  io::write_file_atomic(sweep.manifest_path(), manifest_yaml(manifest));
  return sweep;
}

SweepDirectory SweepDirectory::open(const std::string& root) {
  SweepDirectory sweep;
  sweep.root_ = root;
  if (!fs::exists(sweep.manifest_path()))
    throw UsageError(root + ": not a sweep directory (no sweep.yaml; gin sweep writes one)");
  sweep.manifest_ = read_manifest(sweep.manifest_path());
  const Config config = load_config(sweep.config_path());
  sweep.total_steps_ = config.train.total_steps;
  sweep.method_ = config.method_label();
  return sweep;
}

std::string SweepDirectory::run_dir(std::size_t index) const {
  if (index >= manifest_.seeds.size())
    throw UsageError("task " + std::to_string(index) + " is out of range: the sweep in " + root_ +
                     " has tasks 0 to " + std::to_string(manifest_.seeds.size() - 1));
  return root_ + "/seed_" + std::to_string(manifest_.seeds[index]);
}

std::string SweepDirectory::child_log(std::size_t index) const { return run_dir(index) + ".log"; }

RunProgress SweepDirectory::progress(std::size_t index) const {
  const RunDirectory run{run_dir(index)};
  RunProgress p;
  if (!fs::exists(run.config())) return p;
  p.state = RunState::kStarted;
  const std::string checkpoint = resolve_checkpoint_dir(run.latest_checkpoint());
  if (!checkpoint.empty()) {
    const std::string runner = checkpoint + "/runner.yaml";
    p.step = runner_state_from_yaml(read_file(runner), runner).step;
  }
  if (p.step >= total_steps_ && fs::exists(run.eval_json())) p.state = RunState::kFinished;
  return p;
}

std::vector<std::string> SweepDirectory::train_argv(std::size_t index, bool resume) const {
  const std::string run = run_dir(index);
  std::vector<std::string> argv{"gin",
                                "train",
                                config_path(),
                                "--run-dir",
                                run,
                                "--set",
                                "seed=" + std::to_string(manifest_.seeds[index])};
  if (resume && fs::exists(RunDirectory{run}.config())) argv.push_back("--resume");
  if (manifest_.restarts > 0) {
    argv.push_back("--restarts");
    argv.push_back(std::to_string(manifest_.restarts));
  }
  return argv;
}

SweepRank sweep_rank_from_environment() {
  const std::pair<const char*, const char*> sources[] = {
      {"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"}, {"SLURM_PROCID", "SLURM_STEP_NUM_TASKS"}};
  for (const auto& [rank_name, size_name] : sources) {
    const long rank = environment_number(rank_name);
    const long size = environment_number(size_name);
    if (rank < 0 || size < 0) continue;
    if (size < 1 || rank >= size)
      throw Error(std::string(rank_name) + "=" + std::to_string(rank) + " is not a rank of " +
                  size_name + "=" + std::to_string(size));
    return SweepRank{static_cast<int>(rank), static_cast<int>(size),
                     std::string(rank_name) + "/" + size_name};
  }
  return SweepRank{};
}

std::vector<std::size_t> share_of_tasks(std::size_t tasks, int rank, int size) {
  std::vector<std::size_t> share;
  for (std::size_t i = static_cast<std::size_t>(rank); i < tasks;
       i += static_cast<std::size_t>(size))
    share.push_back(i);
  return share;
}

long parse_slurm_time(const std::string& text) {
  if (text == "INFINITE" || text == "UNLIMITED" || text == "infinite" || text == "unlimited")
    return -1;
  // Slurm's forms; the first group is days when a '-' follows it.
  static const std::regex form(
      R"(^(?:(\d+)-(\d+)(?::(\d+)(?::(\d+))?)?|(\d+)(?::(\d+)(?::(\d+))?)?)$)");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw UsageError("--time: '" + text +
                     "' is not a Slurm time limit (allowed: MINUTES, MINUTES:SECONDS, "
                     "HOURS:MINUTES:SECONDS, DAYS-HOURS, DAYS-HOURS:MINUTES, "
                     "DAYS-HOURS:MINUTES:SECONDS, INFINITE)");
  auto part = [&](int i) { return m[i].matched ? std::stol(m[i].str()) : 0L; };
  long seconds = 0;
  if (m[1].matched)
    seconds = ((part(1) * 24 + part(2)) * 60 + part(3)) * 60 + part(4);
  else if (m[7].matched)
    seconds = (part(5) * 60 + part(6)) * 60 + part(7);
  else
    seconds = part(5) * 60 + part(6);
  if (seconds <= 0) throw UsageError("--time: '" + text + "' is no time at all");
  return seconds;
}

void check_slurm_partition(const std::string& text) {
  static const std::regex names(R"(^[A-Za-z0-9_.\-]+(,[A-Za-z0-9_.\-]+)*$)");
  if (!std::regex_match(text, names))
    throw UsageError("--partition: '" + text +
                     "' is not a partition name (letters, digits, '_', '-', '.'; several "
                     "separated by commas)");
}

std::string slurm_batch_script(const SweepDirectory& sweep, const SlurmOptions& options,
                               int cpus_per_task, const std::string& gin) {
  const std::string dir = fs::absolute(sweep.root()).lexically_normal().string();
  std::ostringstream s;
  s << "#!/bin/bash\n";
  s << "# Written by gin sweep --slurm: one array task per seed of sweep.yaml. Each task trains\n"
       "# its seed into seed_S/ and resumes from that run's latest checkpoint when it runs\n"
       "# again: requeued after a preemption, or resubmitted (sbatch this file; sbatch\n"
       "# --array=I,J this file for some tasks). A finished run's task ends at once.\n";
  s << "#SBATCH --job-name=gin-sweep-" << sweep.method() << "\n";
  s << "#SBATCH --array=0-" << sweep.size() - 1 << "\n";
  s << "#SBATCH --ntasks=1\n";
  s << "#SBATCH --cpus-per-task=" << cpus_per_task << "\n";
  if (!options.partition.empty()) s << "#SBATCH --partition=" << options.partition << "\n";
  if (!options.time.empty()) s << "#SBATCH --time=" << options.time << "\n";
  s << "#SBATCH --output=" << dir << "/slurm-%A_%a.out\n";
  s << "#SBATCH --open-mode=append\n";
  s << "#SBATCH --requeue\n";
  // To the batch shell, which is gin itself (exec): the run stops at the end of its episode
  // and checkpoints before the time limit.
  s << "#SBATCH --signal=B:TERM@" << options.stop_before_limit_s << "\n";
  s << "exec " << shell_word(gin) << " sweep --task \"$SLURM_ARRAY_TASK_ID\" --out-dir "
    << shell_word(dir) << "\n";
  return s.str();
}

std::string parse_sbatch_job_id(const std::string& out) {
  std::string id = out.substr(0, out.find_first_of(";\n"));
  while (!id.empty() && std::isspace(static_cast<unsigned char>(id.back()))) id.pop_back();
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw Error("sbatch answered '" + out + "', not a job id");
  return id;
}

}  // namespace gin::experiments
