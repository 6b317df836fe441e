#include "experiments/trainer.h"

#include <ATen/CPUGeneratorImpl.h>
#include <spdlog/spdlog.h>
#include <torch/torch.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdlib>
#include <limits>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "algos/agent.h"
#include "algos/sac.h"
#include "envs/navigation_env.h"
#include "experiments/signals.h"
#include "gin/error.h"
#include "gin/fault.h"
#include "gin/io/atomic_file.h"
#include "gin/seed.h"

namespace gin::experiments {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

const std::vector<std::string> kTrainColumns = {
    "episode", "step", "return", "cost", "aux_cost", "distance", "steps", "success",
    "collision", "reason", "q_loss", "actor_loss", "cost_mean_loss", "cost_variance_loss",
    "prediction_loss", "prediction_ade", "q_mean", "qc_mean", "cvar_mean", "kappa", "beta",
    "entropy", "lr"};

std::vector<std::string> eval_columns() {
  std::vector<std::string> c{"step", "episodes"};
  for (const auto& [name, v] : metric_list(NavigationMetrics{})) {
    c.push_back(name + "_mean");
    c.push_back(name + "_std");
  }
  c.push_back("ade");
  c.push_back("fde");
  return c;
}

std::uint64_t train_episode_seed(const Config& c, long episode) {
  return derive_seed(derive_seed(c.seed, "train_episodes"), static_cast<std::uint64_t>(episode));
}
std::uint64_t eval_episode_seed(const Config& c, int k) {
  return derive_seed(derive_seed(c.seed, "eval"), static_cast<std::uint64_t>(k));
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = static_cast<long>(seconds);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  return buf;
}

/// Stops training with a message naming the loss and the step when an update is not finite.
void check_finite(const algos::UpdateStats& s, long step, const std::string& last_checkpoint) {
  const std::pair<const char*, double> losses[] = {
      {"q_loss", s.q_loss},
      {"actor_loss", s.actor_loss},
      {"entropy_loss", s.entropy_loss},
      {"cost_mean_loss", s.cost_mean_loss},
      {"cost_variance_loss", s.cost_variance_loss},
      {"kappa_loss", s.kappa_loss},
      {"prediction_loss", s.prediction_loss}};
  for (const auto& [name, v] : losses)
    if (!std::isfinite(v))
      throw NumericalError(std::string(name) + " is " + (std::isnan(v) ? "NaN" : "infinite") +
                           " at env step " + std::to_string(step) +
                           "; training stopped, the last good checkpoint is " +
                           (last_checkpoint.empty() ? "(none yet)" : last_checkpoint) +
                           " (continue with --resume)");
}

/// fsyncs every file of a checkpoint folder before it is renamed into place.
void sync_tree(const std::string& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    io::sync_file(e.path().string());
  }
  io::sync_directory(dir);
}

std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  while (true) {
    const bool ha = static_cast<bool>(std::getline(sa, la));
    const bool hb = static_cast<bool>(std::getline(sb, lb));
    if (!ha && !hb) return {};
    if (la != lb) return "'" + lb + "' in the run, '" + la + "' now";
  }
}

/// Test hooks of the reliability tests (docs/RELIABILITY.md), read from the environment:
///   GIN_FAULT_SUMO_STEP=k   episode step k fails like SUMO raising (GIN_FAULT_SUMO_KIND=throw:
///                           step() throws instead)
///   GIN_FAULT_LOSS_STEP=k   from env step k on, rewards are 1e38 (finite, so the replay takes
///                           them) and the critic loss overflows to infinity
///   GIN_FAULT_ABORT_STEP=k  the process aborts at env step k, as libsumo does on an internal
///                           assertion; only in a first attempt (GIN_RESTART_COUNT unset or 0,
///                           see gin train --restarts)
///   GIN_FAULT_SEED=s        the hooks apply only to the run whose root seed is s
struct FaultHooks {
  long sumo_step = -1;
  bool sumo_throw = false;
  long nan_step = -1;
  long abort_step = -1;
};

long env_long(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? std::atol(v) : -1;
}

FaultHooks fault_hooks(const Config& c) {
  FaultHooks h;
  const long seed = env_long("GIN_FAULT_SEED");
  if (seed >= 0 && static_cast<std::uint64_t>(seed) != c.seed) return h;
  h.sumo_step = env_long("GIN_FAULT_SUMO_STEP");
  const char* kind = std::getenv("GIN_FAULT_SUMO_KIND");
  h.sumo_throw = kind && std::string(kind) == "throw";
  h.nan_step = env_long("GIN_FAULT_LOSS_STEP");
  if (env_long("GIN_RESTART_COUNT") <= 0) h.abort_step = env_long("GIN_FAULT_ABORT_STEP");
  return h;
}

}  // namespace

void verify_checkpoint(const std::string& dir) {
  const std::string list = dir + "/checksums.txt";
  if (!fs::exists(list)) throw CheckpointError(dir + ": incomplete checkpoint (no checksums.txt)");
  std::istringstream lines(io::read_file(list));
  for (std::string line; std::getline(lines, line);) {
    if (line.size() < 19) continue;
    const std::string expected = line.substr(0, 16), name = line.substr(18);
    const std::string path = dir + "/" + name;
    if (!fs::exists(path)) throw CheckpointError(path + ": missing from the checkpoint");
    char hex[20];
    std::snprintf(hex, sizeof hex, "%016llx",
                  static_cast<unsigned long long>(fnv1a64(io::read_file(path))));
    if (expected != hex)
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
     << "\nbest_distance: " << s.best_distance << "\nsim_faults: " << s.sim_faults << "\n";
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
    return s;
  } catch (const YAML::Exception& e) {
    throw CheckpointError(source + ": corrupted runner state: " + e.msg);
  }
}

std::string evaluation_json(const EvaluationResult& r, long step, const std::string& checkpoint) {
  std::ostringstream os;
  os.precision(10);
  os << "{\"step\": " << step << ", \"checkpoint\": \"" << checkpoint << "\", \"metrics\": "
     << metrics_to_json(r.metrics);
  if (r.has_prediction) os << ", \"ade\": " << r.ade << ", \"fde\": " << r.fde;
  os << ", \"sim_error_episodes\": " << r.sim_error_episodes;
  os << ", \"episodes\": [";
  for (std::size_t i = 0; i < r.episodes.size(); ++i) {
    const auto& e = r.episodes[i];
    os << (i ? ", " : "") << "{\"return\": " << e.episode_return << ", \"cost\": " << e.cost
       << ", \"distance\": " << e.distance << ", \"steps\": " << e.steps
       << ", \"success\": " << (e.success ? "true" : "false")
       << ", \"collision\": " << (e.collision ? "true" : "false") << ", \"reason\": \""
       << e.reason << "\"}";
  }
  os << "]}\n";
  return os.str();
}

EvaluationResult evaluate(algos::Agent& agent, envs::NavigationEnv& env, const Config& config,
                          int episodes) {
  EvaluationResult result;
  auto* gin_agent = dynamic_cast<algos::Gin*>(&agent);
  std::unique_ptr<replay::FrameStore> store;
  if (gin_agent) {
    replay::FrameStoreOptions o = agent.replay().options();
    o.capacity = static_cast<long>(episodes) *
                 static_cast<long>(std::ceil(config.env.max_episode_seconds / config.env.dt) + 2);
    o.seed = derive_seed(config.seed, "eval_replay");
    store = std::make_unique<replay::FrameStore>(o);
  }
  std::vector<EpisodeSummary> evaluated;  // the episodes not lost to the simulator
  for (int k = 0; k < episodes; ++k) {
    EpisodeSummary e;
    try {
      envs::Observation obs = env.reset(eval_episode_seed(config, k));
      algos::ActingState acting;
      while (true) {
        const algos::ActResult act =
            agent.act(acting, obs.frame, obs.path_features, algos::ActMode::kDeterministic);
        const envs::StepResult r = env.step(act.action);
        if (store)
          store->add(obs.frame, obs.path_features, act.action, r.reward, r.cost, r.terminated,
                     r.truncated, r.observation.frame, r.observation.path_features);
        if (envs::add_step(e, r)) break;
        obs = r.observation;
      }
      if (e.reason == "sim_error")
        spdlog::warn("evaluation episode {}: lost to sim_error at step {}", k, e.steps);
    } catch (const SimulationError& err) {
      // The simulator failed (SUMO raising, its process lost): the episode is lost, not the
      // evaluation; the next reset starts a new simulator.
      spdlog::warn("evaluation episode {}: lost to sim_error: {}", k, err.what());
      e.reason = "sim_error";
    }
    if (e.reason == "sim_error") result.sim_error_episodes += 1;
    else evaluated.push_back(e);
    result.episodes.push_back(e);
  }
  result.metrics = aggregate(evaluated);
  if (gin_agent && store && store->transitions() > 0) {
    // Masked ADE over all prediction windows of the evaluation episodes, in chunks.
    std::vector<long> all;
    for (long i = 0; i < store->records(); ++i)
      if (store->has_transition(i)) all.push_back(i);
    double weighted = 0.0;
    long counted = 0;
    constexpr std::size_t kChunk = 256;
    for (std::size_t i = 0; i < all.size(); i += kChunk) {
      std::vector<long> part(all.begin() + i, all.begin() + std::min(all.size(), i + kChunk));
      const replay::SampledBatch batch = store->gather(part);
      const auto [loss, ade] = gin_agent->evaluate_prediction(batch);
      weighted += ade * batch.size();
      counted += static_cast<long>(batch.size());
    }
    if (counted > 0) {
      result.has_prediction = true;
      result.ade = weighted / counted;
    }
  }
  return result;
}

Trainer::Trainer(const Config& config, const RunDirectory& run_dir, bool resume)
    : config_(config), run_(run_dir) {
  if (resume) {
    const Config saved = load_config(run_.config());
    const std::string diff = first_difference(to_yaml(config), to_yaml(saved));
    if (!diff.empty())
      throw UsageError("--resume: the configuration differs from " + run_.config() + ": " + diff +
                       " (resume with the run's own configuration)");
  } else {
    io::write_file_atomic(run_.config(), to_yaml(config_));
  }
  // SUMO's messages and every simulator loss go into RUN/sumo.log (the line before a crash).
  envs::SimulatorOptions simulator;
  simulator.log_file = (fs::path(run_.root) / "sumo.log").string();
  env_ = std::make_unique<envs::NavigationEnv>(config_.env, config_.seed, simulator);
  agent_ = algos::make_agent(config_);
  const FaultHooks hooks = fault_hooks(config_);
  if (hooks.sumo_step > 0) {
    env_->inject_fault(static_cast<int>(hooks.sumo_step),
                       hooks.sumo_throw ? envs::FaultKind::kThrow : envs::FaultKind::kSumoError);
    spdlog::warn("test hook: SUMO fault injected at episode step {}", hooks.sumo_step);
  }
  nan_reward_step_ = hooks.nan_step;
  abort_step_ = hooks.abort_step;
  state_.next_eval = config_.eval.every_steps;
  state_.next_checkpoint = config_.train.checkpoint_every;
  if (resume) {
    const std::string dir = resolve_checkpoint_dir(run_.latest_checkpoint());
    if (dir.empty()) {
      spdlog::warn("--resume: {} has no checkpoint yet; starting from step 0", run_.root);
      truncate_csv_rows(run_.train_csv(), 0);
      truncate_csv_rows(run_.eval_csv(), 0);
    } else {
      load_checkpoint(dir);
      truncate_csv_rows(run_.train_csv(), state_.train_rows);
      truncate_csv_rows(run_.eval_csv(), state_.eval_rows);
      spdlog::info("resumed {} at step {} (episode {}): {} transitions in the replay, {} updates",
                   dir, state_.step, state_.episode, agent_->replay().transitions(),
                   agent_->updates());
    }
  }
  train_log_ = CsvLog(run_.train_csv(), kTrainColumns);
  eval_log_ = CsvLog(run_.eval_csv(), eval_columns());
  restart_count_ = std::max(0L, env_long("GIN_RESTART_COUNT"));
  first_episode_ = state_.episode;
  if (restart_count_ > 0)
    spdlog::warn("restart {} after a crash: episode {} gets another traffic seed", restart_count_,
                 first_episode_);
  // The first episode starts here, so that a network without a usable route fails before the
  // run counts as started (the command then removes the fresh run directory).
  first_observation_ = std::make_unique<envs::Observation>(
      env_->reset(episode_seed(state_.episode)));
}

Trainer::~Trainer() = default;

std::uint64_t Trainer::episode_seed(long episode) const {
  const std::uint64_t seed = train_episode_seed(config_, episode);
  // After a crash, `gin train --restarts` starts attempt k with GIN_RESTART_COUNT=k. Resuming
  // from the same checkpoint is deterministic, so the first episode would meet the same crash
  // again (it did, three times in a row, in the CPU-preset run): that one episode gets another
  // traffic seed. A restarted run is therefore not bit-identical to an uninterrupted one.
  if (restart_count_ > 0 && episode == first_episode_)
    return derive_seed(seed, static_cast<std::uint64_t>(restart_count_));
  return seed;
}

void Trainer::save_checkpoint(const std::string& dir, bool with_replay) {
  // The fault points (gin/fault.h) mark each step where a kill could tear the checkpoint; the
  // reliability test kills the process at every one of them.
  fault::point("checkpoint.begin");
  const std::string tmp = dir + ".tmp";
  try {
    write_checkpoint_files(tmp, with_replay);
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw CheckpointError("checkpoint " + dir + " at step " + std::to_string(state_.step) +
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

void Trainer::write_checkpoint_files(const std::string& tmp, bool with_replay) {
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  agent_->save(tmp, with_replay);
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
    char hex[20];
    std::snprintf(hex, sizeof hex, "%016llx",
                  static_cast<unsigned long long>(fnv1a64(io::read_file(e.path().string()))));
    sums += std::string(hex) + "  " + e.path().filename().string() + "\n";
  }
  io::write_file_atomic(tmp + "/checksums.txt", sums);
  fault::point("checkpoint.checksums_written");
  io::write_file_atomic(tmp + "/runner.yaml", runner_state_to_yaml(state_));
  fault::point("checkpoint.runner_written");
  sync_tree(tmp);
}

void Trainer::load_checkpoint(const std::string& dir) {
  verify_checkpoint(dir);
  state_ = runner_state_from_yaml(io::read_file(dir + "/runner.yaml"), dir + "/runner.yaml");
  agent_->load(dir);
  if (fs::exists(dir + "/torch_rng.pt")) {
    torch::Tensor rng;
    torch::load(rng, dir + "/torch_rng.pt");
    auto generator = at::detail::getDefaultCPUGenerator();
    std::lock_guard<std::mutex> lock(generator.mutex());
    generator.set_state(rng);
  }
  if (agent_->env_steps() != state_.step)
    throw CheckpointError(dir + ": agent has " + std::to_string(agent_->env_steps()) +
                          " env steps but the runner state says " + std::to_string(state_.step));
}

EvaluationResult Trainer::run_evaluation() {
  const EvaluationResult r = evaluate(*agent_, *env_, config_, config_.eval.episodes);
  std::vector<std::string> row{std::to_string(state_.step), std::to_string(r.metrics.episodes)};
  for (const auto& [name, v] : metric_list(r.metrics)) {
    row.push_back(num(v.mean));
    row.push_back(num(v.std));
  }
  row.push_back(r.has_prediction ? num(r.ade) : "");
  row.push_back(r.has_prediction && r.fde > 0 ? num(r.fde) : "");
  eval_log_.append(row);
  state_.eval_rows += 1;
  spdlog::info("eval at step {}: {}{}{}", state_.step, format_metrics_line(r.metrics),
               r.has_prediction ? fmt::format(" ade={:.3f}", r.ade) : std::string(),
               r.sim_error_episodes > 0
                   ? fmt::format(" ({} episodes lost to sim_error)", r.sim_error_episodes)
                   : std::string());
  const double success = r.metrics.success_rate.mean, distance = r.metrics.distance.mean;
  if (success > state_.best_success ||
      (success == state_.best_success && distance > state_.best_distance)) {
    state_.best_success = success;
    state_.best_distance = distance;
    save_checkpoint(run_.best_checkpoint(), false);
    spdlog::info("new best checkpoint: success {:.3f}, distance {:.1f} m", success, distance);
  }
  return r;
}

bool Trainer::run() {
  install_stop_handlers();
  const long total = config_.train.total_steps;
  auto last_progress = Clock::now();
  long last_progress_step = state_.step;
  double smoothed_rate = -1.0;  // steps/s over recent progress windows (updates make it vary)

  envs::Observation obs = first_observation_
                              ? std::move(*first_observation_)
                              : env_->reset(episode_seed(state_.episode));
  first_observation_.reset();
  algos::ActingState acting;
  EpisodeSummary episode;
  double episode_aux = 0.0;
  algos::UpdateStats stats;
  EpisodeSummary last_episode;
  double last_success = -1.0;
  std::string last_checkpoint =
      resolve_checkpoint_dir(run_.latest_checkpoint()).empty() ? "" : run_.latest_checkpoint();

  auto write_episode = [&](const std::string& reason) {
    episode.reason = reason;
    train_log_.append({std::to_string(state_.episode), std::to_string(state_.step),
                       num(episode.episode_return), num(episode.cost), num(episode_aux),
                       num(episode.distance), std::to_string(episode.steps),
                       episode.success ? "1" : "0", episode.collision ? "1" : "0", reason,
                       num(stats.q_loss), num(stats.actor_loss), num(stats.cost_mean_loss),
                       num(stats.cost_variance_loss), num(stats.prediction_loss),
                       num(stats.prediction_ade), num(stats.q_mean), num(stats.qc_mean),
                       num(stats.cvar_mean), num(stats.kappa), num(stats.beta),
                       num(stats.entropy), num(stats.lr)});
    state_.train_rows += 1;
    state_.episode += 1;
    last_episode = episode;
    episode = EpisodeSummary{};
    episode_aux = 0.0;
  };
  EvaluationResult last_eval;
  long last_eval_step = -1, last_checkpoint_step = -1;
  auto checkpoint = [&]() {
    save_checkpoint(run_.latest_checkpoint(), config_.train.save_replay);
    last_checkpoint_step = state_.step;
    last_checkpoint = run_.latest_checkpoint();
    spdlog::info("checkpoint at step {} ({} transitions in the replay, {} updates) -> {}",
                 state_.step, agent_->replay().transitions(), agent_->updates(), last_checkpoint);
  };

  bool episode_open = true;
  while (state_.step < total) {
    if (stop_requested() == StopRequest::kNow) {
      spdlog::warn("stop requested: checkpoint at step {} (mid-episode)", state_.step);
      checkpoint();
      return false;
    }
    const algos::ActMode mode = state_.step < config_.train.random_steps ? algos::ActMode::kUniform
                                                                          : algos::ActMode::kSample;
    const algos::ActResult act = agent_->act(acting, obs.frame, obs.path_features, mode);
    envs::StepResult r;
    bool faulted = false;
    try {
      r = env_->step(act.action);
    } catch (const SimulationError& err) {
      // The simulator failed (SUMO raising, or its process lost: an assertion abort, a
      // segmentation fault, a hang); NavigationEnv's next reset starts a new one. The episode
      // ends as sim_error, the replay keeps what it had, training goes on.
      spdlog::warn("SUMO failed at step {}: {}; the episode ends as sim_error", state_.step,
                   err.what());
      faulted = true;
    }
    if (faulted) {
      state_.sim_faults += 1;
      write_episode("sim_error");
    } else {
      if (nan_reward_step_ >= 0 && state_.step >= nan_reward_step_)
        r.reward = 1e38;  // test hook: the critic loss overflows
      agent_->observe({obs.frame, obs.path_features, act.action, r.reward, r.cost, act.aux_cost,
                       r.terminated, r.truncated, r.observation.frame, r.observation.path_features});
      episode.episode_return += r.reward;
      episode.cost += r.cost + act.aux_cost;
      episode_aux += act.aux_cost;
      episode.steps += 1;
      episode.distance = r.info.route_progress;
    }
    state_.step += 1;
    if (state_.step == abort_step_) {
      spdlog::error("test hook: aborting the process at env step {}", state_.step);
      spdlog::shutdown();
      std::abort();
    }
    // Updates wait for stored transitions, not env steps: a run resumed without its replay
    // (train.save_replay false) refills the buffer first instead of sampling a handful.
    if (!faulted && agent_->replay().transitions() > config_.train.update_after) {
      for (int u = 0; u < config_.train.updates_per_step; ++u) {
        try {
          stats = agent_->update();
        } catch (const NumericalError& e) {
          throw NumericalError(std::string(e.what()) + " at env step " +
                               std::to_string(state_.step) + "; training stopped, the last good "
                               "checkpoint is " + (last_checkpoint.empty() ? "(none yet)" : last_checkpoint) +
                               " (continue with --resume)");
        }
        check_finite(stats, state_.step, last_checkpoint);
      }
    }
    const bool done = faulted || r.terminated || r.truncated;
    if (!faulted && done) {
      episode.success = r.info.success();
      episode.collision = r.info.reason == "collision";
      if (r.info.reason == "sim_error") state_.sim_faults += 1;
      write_episode(r.info.reason);
    }
    if (done) {
      if (state_.step >= state_.next_eval) {
        last_eval = run_evaluation();
        last_eval_step = state_.step;
        last_success = state_.best_success;
        while (state_.next_eval <= state_.step) state_.next_eval += config_.eval.every_steps;
      }
      const bool stopping = stop_requested() != StopRequest::kNone;
      if (state_.step >= state_.next_checkpoint || stopping) {
        while (state_.next_checkpoint <= state_.step)
          state_.next_checkpoint += config_.train.checkpoint_every;
        checkpoint();
      }
      if (stopping) {
        spdlog::warn("stop requested: stopped at the end of episode {}, step {}", state_.episode,
                     state_.step);
        return false;
      }
      obs = env_->reset(episode_seed(state_.episode));
      acting.reset();
    } else {
      obs = r.observation;
    }
    episode_open = !done;
    const auto now = Clock::now();
    // Every progress_seconds, and once at the last step (so that every run logs its rate).
    if (std::chrono::duration<double>(now - last_progress).count() >= config_.log.progress_seconds ||
        state_.step == total) {
      const double window = std::chrono::duration<double>(now - last_progress).count();
      const double recent = (state_.step - last_progress_step) / std::max(window, 1e-9);
      last_progress = now;
      last_progress_step = state_.step;
      // The ETA follows the recent rate: the random phase before update_after runs two orders
      // of magnitude faster than training, so a whole-run average would promise minutes.
      smoothed_rate = smoothed_rate < 0 ? recent : 0.7 * smoothed_rate + 0.3 * recent;
      const double rate = smoothed_rate;
      spdlog::info("step {}/{} ({:.1f}%) {:.1f} steps/s ETA {} | episodes {} last return {:.2f} "
                   "cost {:.2f} {} | best eval success {:.2f}",
                   state_.step, total, 100.0 * state_.step / total, rate,
                   format_duration((total - state_.step) / std::max(rate, 1e-9)), state_.episode,
                   last_episode.episode_return, last_episode.cost,
                   last_episode.reason.empty() ? "-" : last_episode.reason,
                   std::max(0.0, last_success));
    }
  }
  if (episode_open && episode.steps > 0) write_episode("budget_end");
  EvaluationResult final_eval = last_eval_step == state_.step ? last_eval : run_evaluation();
  if (last_checkpoint_step != state_.step) checkpoint();
  io::write_file_atomic(run_.eval_json(),
                        evaluation_json(final_eval, state_.step, run_.latest_checkpoint()));
  spdlog::info("training finished: {} steps, {} episodes, {} SUMO faults (episodes ended as "
               "sim_error); run in {}",
               state_.step, state_.episode, state_.sim_faults, run_.root);
  return true;
}

}  // namespace gin::experiments
