// The training loop over train.envs environments. One batch: every environment's observation
// is acted on together (algos::Wcsac::act over the batch, draws in environment order), the K
// steps are sent to the K simulators and received (envs/env_pool.h), then each environment's
// transition is observed in environment order and followed by its updates, exactly as one
// environment's step would be. With train.envs 1 this is the single-environment loop.
#include "experiments/trainer.h"

#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "algos/agent.h"
#include "algos/wcsac.h"
#include "envs/env_pool.h"
#include "envs/navigation_env.h"
#include "envs/rule_driver.h"
#include "experiments/signals.h"
#include "experiments/trainer_state.h"
#include "gin/error.h"
#include "gin/fault.h"
#include "gin/io/atomic_file.h"
#include "gin/random.h"
#include "gin/seed.h"
#include "experiments/simulators.h"

namespace gin::experiments {
namespace fs = std::filesystem;
namespace {

const std::vector<std::string> kTrainColumns = {"episode",         "step",
                                                "return",          "cost",
                                                "aux_cost",        "distance",
                                                "steps",           "success",
                                                "collision",       "reason",
                                                "q_loss",          "actor_loss",
                                                "cost_mean_loss",  "cost_variance_loss",
                                                "prediction_loss", "prediction_ade",
                                                "q_mean",          "qc_mean",
                                                "cvar_mean",       "kappa",
                                                "cvar_weight",     "beta",
                                                "entropy",         "lr"};

/// The reward the loss test fault (GIN_FAULT_LOSS_STEP) writes: finite, so the replay takes it,
/// and large enough for the critic loss to overflow.
constexpr double kOverflowingReward = 1e38;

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

std::string checkpoint_hint(const std::string& last_checkpoint) {
  return "; training stopped, the last good checkpoint is " +
         (last_checkpoint.empty() ? std::string("(none yet)") : last_checkpoint) +
         " (continue with --resume)";
}

/// Stops training with a message naming the loss and the step when an update is not finite.
void check_finite(const algos::UpdateStats& s, long step, const std::string& last_checkpoint) {
  const std::pair<const char*, double> losses[] = {{"q_loss", s.q_loss},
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
                           checkpoint_hint(last_checkpoint));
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

long restart_count_from_environment() {
  const char* v = std::getenv("GIN_RESTART_COUNT");  // set by gin train --restarts
  return v && *v ? std::max(0L, std::atol(v)) : 0;
}

}  // namespace

/// The trainer's test faults, read through gin/fault.h (its list of GIN_FAULT_* settings).
struct Trainer::TestFaults {
  long sumo_step = -1;      ///< GIN_FAULT_SUMO_STEP
  bool sumo_throw = false;  ///< GIN_FAULT_SUMO_KIND=throw
  long loss_step = -1;      ///< GIN_FAULT_LOSS_STEP
  long abort_step = -1;     ///< GIN_FAULT_ABORT_STEP, in a first attempt only

  static TestFaults read(std::uint64_t seed, long restart_count) {
    TestFaults f;
    const long only_seed = fault::setting("SEED");
    if (only_seed >= 0 && static_cast<std::uint64_t>(only_seed) != seed) return f;
    f.sumo_step = fault::setting("SUMO_STEP");
    f.sumo_throw = fault::text_setting("SUMO_KIND") == "throw";
    f.loss_step = fault::setting("LOSS_STEP");
    if (restart_count == 0) f.abort_step = fault::setting("ABORT_STEP");
    return f;
  }
};

struct Trainer::Taken {
  algos::ActResult act;
  envs::EnvPool::StepOutcome outcome;
  bool expert = false;  ///< the rule driver's warm-up action: a demonstration
};

Trainer::Trainer(const Config& config, const RunDirectory& run_dir, bool resume)
    : config_(config), run_(run_dir) {
  if (resume) {
    Config saved = load_config(run_.config());
    // Where the simulators run is not part of the experiment: a run may resume on others.
    saved.env.workers_at = config.env.workers_at;
    saved.env.workers_reconnect_s = config.env.workers_reconnect_s;
    const std::string diff = first_difference(to_yaml(config), to_yaml(saved));
    if (!diff.empty())
      throw UsageError("--resume: the configuration differs from " + run_.config() + ": " + diff +
                       " (resume with the run's own configuration)");
  } else {
    io::write_file_atomic(run_.config(), to_yaml(config_));
  }
  // SUMO's messages and every simulator loss go into RUN/sumo.log (the line before a crash).
  pool_ = std::make_unique<envs::EnvPool>(
      config_.env, config_.seed, config_.train.envs,
      simulator_options((fs::path(run_.root) / "sumo.log").string()));
  agent_ = algos::make_agent(config_);
  restart_count_ = restart_count_from_environment();
  faults_ = std::make_unique<TestFaults>(TestFaults::read(config_.seed, restart_count_));
  if (faults_->sumo_step > 0) {
    pool_->env(0).inject_fault(
        static_cast<int>(faults_->sumo_step),
        faults_->sumo_throw ? envs::FaultKind::kThrow : envs::FaultKind::kSumoError);
    spdlog::warn("test hook: SUMO fault injected at episode step {}", faults_->sumo_step);
  }
  restore(resume);
  train_log_ = CsvLog(run_.train_csv(), kTrainColumns);
  eval_log_ = CsvLog(run_.eval_csv(), eval_columns());
  // The first episodes start here, so that a network without a usable route fails before the
  // run counts as started (the command then removes the fresh run directory).
  std::vector<int> all;
  for (int i = 0; i < pool_->size(); ++i) all.push_back(i);
  start_episodes(all);
}

Trainer::~Trainer() = default;

void Trainer::restore(bool resume) {
  state_.next_eval = config_.eval.every_steps;
  state_.next_checkpoint = config_.train.checkpoint_every;
  const std::string dir = resume ? resolve_checkpoint_dir(run_.latest_checkpoint()) : "";
  if (resume && dir.empty())
    spdlog::warn("--resume: {} has no checkpoint yet; starting from step 0", run_.root);
  if (!dir.empty()) {
    state_ = read_checkpoint(dir, *agent_);
    spdlog::info("resumed {} at step {} (episode {}): {} transitions in the replay, {} updates",
                 dir, state_.step, state_.episode, agent_->replay().transitions(),
                 agent_->updates());
  }
  if (resume) {
    truncate_csv_rows(run_.train_csv(), state_.train_rows);
    truncate_csv_rows(run_.eval_csv(), state_.eval_rows);
  }
  // Episodes running at the checkpoint start again from their beginning, each in its
  // environment; a fresh run starts episodes 0..K-1.
  std::vector<long> running = state_.env_episodes;
  if (running.empty() && pool_->size() == 1) running = {state_.next_episode};
  if (running.empty() && state_.step == 0)
    for (int i = 0; i < pool_->size(); ++i) running.push_back(state_.next_episode + i);
  if (static_cast<int>(running.size()) != pool_->size())
    throw CheckpointError(dir + ": the checkpoint has " + std::to_string(running.size()) +
                          " training environments, train.envs is " + std::to_string(pool_->size()));
  for (int i = 0; i < pool_->size(); ++i) {
    auto slot = std::make_unique<Slot>();
    slot->env = i;
    slot->episode = running[static_cast<std::size_t>(i)];
    state_.next_episode = std::max(state_.next_episode, slot->episode + 1);
    first_episodes_.insert(slot->episode);
    slots_.push_back(std::move(slot));
  }
  if (restart_count_ > 0)
    for (long e : first_episodes_)
      spdlog::warn("restart {} after a crash: episode {} gets another traffic seed", restart_count_,
                   e);
}

std::uint64_t Trainer::episode_seed(long episode) const {
  const std::uint64_t seed =
      derive_seed(derive_seed(config_.seed, "train_episodes"), static_cast<std::uint64_t>(episode));
  // After a crash, `gin train --restarts` starts attempt k with GIN_RESTART_COUNT=k. Resuming
  // from the same checkpoint is deterministic, so the first episodes would meet the same crash
  // again (one did, three times in a row, in the CPU-preset run): those get another traffic
  // seed. A restarted run is therefore not bit-identical to an uninterrupted one.
  if (restart_count_ > 0 && first_episodes_.count(episode) > 0)
    return derive_seed(seed, static_cast<std::uint64_t>(restart_count_));
  return seed;
}

void Trainer::start_episodes(const std::vector<int>& envs) {
  std::vector<envs::EnvPool::ResetRequest> requests;
  for (int i : envs)
    requests.push_back({i, episode_seed(slots_[static_cast<std::size_t>(i)]->episode)});
  const auto outcomes = pool_->reset(requests);
  for (std::size_t k = 0; k < envs.size(); ++k) {
    // A simulator that cannot start an episode (twice in a row: envs/navigation_env.h) is not
    // one episode's fault: the run stops with SUMO's message.
    if (!outcomes[k].ok()) throw SimulationError(outcomes[k].error);
    Slot& slot = *slots_[static_cast<std::size_t>(envs[k])];
    slot.observation = outcomes[k].observation;
    slot.acting.reset();
    slot.summary = EpisodeSummary{};
    slot.aux_cost = 0.0;
  }
}

bool Trainer::end_episode(Loop& loop, Slot& slot) {
  slot.episode = state_.next_episode++;
  slot.summary = EpisodeSummary{};
  slot.aux_cost = 0.0;
  loop.to_reset.push_back(slot.env);
  if (state_.step >= state_.next_eval) {
    loop.last_eval = run_evaluation();
    loop.last_eval_step = state_.step;
    loop.last_success = state_.best_success;
    while (state_.next_eval <= state_.step) state_.next_eval += config_.eval.every_steps;
  }
  const bool stopping = stop_requested() != StopRequest::kNone;
  if (state_.step >= state_.next_checkpoint || stopping) {
    while (state_.next_checkpoint <= state_.step)
      state_.next_checkpoint += config_.train.checkpoint_every;
    checkpoint(loop);
  }
  if (stopping)
    spdlog::warn("stop requested: stopped at the end of episode {}, step {}", state_.episode,
                 state_.step);
  return !stopping;
}

void Trainer::count_step() {
  state_.step += 1;
  if (state_.step == faults_->abort_step) {
    spdlog::error("test hook: aborting the process at env step {}", state_.step);
    spdlog::shutdown();
    std::abort();
  }
}

void Trainer::clone() {
  const long updates = config_.train.clone_updates;
  spdlog::info("behaviour cloning: {} updates on the {} transitions of the warm-up", updates,
               agent_->replay().transitions());
  const long report = std::max(1L, updates / 10);
  double sum = 0.0;
  for (long u = 1; u <= updates; ++u) {
    sum += agent_->clone_update();
    if (u % report == 0 || u == updates) {
      spdlog::info("behaviour cloning: update {}/{} mean loss {:.4f}", u, updates,
                   sum / static_cast<double>(u % report == 0 ? report : u % report));
      sum = 0.0;
    }
  }
}

void Trainer::update(Loop& loop) {
  if (config_.train.clone_updates > 0 && state_.step == config_.train.random_steps &&
      agent_->replay().transitions() > 0)
    clone();
  // Updates wait for stored transitions, not env steps: a run resumed without its replay
  // (train.save_replay false) refills the buffer first instead of sampling a handful.
  if (agent_->replay().transitions() <= config_.train.update_after) return;
  // A function of the step alone, so a resumed run updates exactly as an uninterrupted one.
  const double rate = config_.train.updates_per_step;
  const auto due = static_cast<long>(std::floor(rate * static_cast<double>(state_.step))) -
                   static_cast<long>(std::floor(rate * static_cast<double>(state_.step - 1)));
  for (long u = 0; u < due; ++u) {
    try {
      loop.stats = agent_->update();
    } catch (const NumericalError& e) {
      throw NumericalError(std::string(e.what()) + " at env step " + std::to_string(state_.step) +
                           checkpoint_hint(loop.last_checkpoint));
    }
    check_finite(loop.stats, state_.step, loop.last_checkpoint);
    if (loop.stats.has_prediction) {
      loop.prediction_loss = loop.stats.prediction_loss;
      loop.prediction_ade = loop.stats.prediction_ade;
    }
  }
}

bool Trainer::take_step(Loop& loop, Slot& slot, Taken& taken) {
  envs::EnvPool::StepOutcome& out = taken.outcome;
  if (!out.ok()) {
    // The simulator failed (SUMO raising, or its process lost: an assertion abort, a
    // segmentation fault, a hang); the environment's next reset starts a new one. The episode
    // ends as sim_error, the replay keeps what it had, training goes on.
    spdlog::warn("SUMO failed at step {}: {}; the episode ends as sim_error", state_.step,
                 out.error);
    state_.sim_faults += 1;
    write_episode_row(loop, slot, EndReason::sim_error);
    count_step();
    return end_episode(loop, slot);
  }
  envs::StepResult& r = out.result;
  if (faults_->loss_step >= 0 && state_.step >= faults_->loss_step) r.reward = kOverflowingReward;
  const algos::ActResult& act = taken.act;
  // The rule driver's warm-up steps are the demonstrations (train.demo_share).
  agent_->observe({slot.observation.frame, slot.observation.path_features, act.action, r.reward,
                   r.cost, act.aux_cost, r.terminated, r.truncated, r.observation.frame,
                   r.observation.path_features, slot.env, taken.expert});
  EpisodeSummary& e = slot.summary;
  e.episode_return += r.reward;
  e.cost += r.cost + act.aux_cost;
  slot.aux_cost += act.aux_cost;
  e.steps += 1;
  e.distance = r.info.route_progress;
  count_step();
  update(loop);
  if (!r.terminated && !r.truncated) {
    slot.observation = std::move(r.observation);
    return true;
  }
  e.success = r.info.success();
  e.collision = r.info.reason == EndReason::collision;
  if (r.info.reason == EndReason::sim_error) state_.sim_faults += 1;
  write_episode_row(loop, slot, r.info.reason);
  return end_episode(loop, slot);
}

std::array<double, 2> Trainer::warmup_action(std::size_t env) {
  Slot& slot = *slots_[env];
  envs::NavigationEnv& e = pool_->env(static_cast<int>(env));
  if (!slot.driver) slot.driver = std::make_unique<envs::RuleDriver>(config_.env, e.network());
  const std::array<double, 2> a = slot.driver->act(slot.observation, e.route());
  // Noise from (seed, step, environment) alone: nothing to checkpoint, resume is exact.
  const std::uint64_t key = static_cast<std::uint64_t>(state_.step) * slots_.size() + env;
  std::mt19937_64 rng(derive_seed(derive_seed(config_.seed, "warmup_noise"), key));
  std::array<double, 2> action{};
  for (std::size_t j = 0; j < action.size(); ++j) {
    // Box-Muller on our own uniforms: the same noise with every standard library.
    const double u1 = unit_uniform(rng), u2 = unit_uniform(rng);
    const double z = std::sqrt(-2.0 * std::log1p(-u1)) * std::cos(6.283185307179586 * u2);
    action[j] = std::clamp(a[j] + config_.train.warmup_noise * z, -1.0, 1.0);
  }
  return action;
}

bool Trainer::step_environments(Loop& loop) {
  if (stop_requested() == StopRequest::kNow) {
    spdlog::warn("stop requested: checkpoint at step {} (mid-episode)", state_.step);
    checkpoint(loop);
    return false;
  }
  const algos::ActMode mode =
      state_.step < config_.train.random_steps ? algos::ActMode::kUniform : algos::ActMode::kSample;
  std::vector<algos::ActInput> inputs;
  for (auto& slot : slots_)
    inputs.push_back({&slot->observation.frame, &slot->observation.path_features, &slot->acting});
  std::vector<algos::ActResult> acts = agent_->act(inputs, mode);
  // The rule driver replaces the uniform warm-up action; the agent acted all the same, so its
  // generator, its acting state and GIN's hazard cost are those of a uniform warm-up.
  const bool expert = mode == algos::ActMode::kUniform && config_.train.warmup_policy == WarmupPolicy::rule;
  if (expert)
    for (std::size_t i = 0; i < slots_.size(); ++i) acts[i].action = warmup_action(i);
  std::vector<envs::EnvPool::StepRequest> requests;
  for (std::size_t i = 0; i < slots_.size(); ++i)
    requests.push_back({static_cast<int>(i), acts[i].action});
  std::vector<envs::EnvPool::StepOutcome> outcomes = pool_->step(requests);
  loop.to_reset.clear();
  // In environment order; the steps past train.total_steps are not taken into training.
  for (std::size_t i = 0; i < slots_.size() && state_.step < config_.train.total_steps; ++i) {
    Taken taken{std::move(acts[i]), std::move(outcomes[i]), expert};
    if (!take_step(loop, *slots_[i], taken)) return false;
  }
  if (state_.step < config_.train.total_steps && !loop.to_reset.empty())
    start_episodes(loop.to_reset);
  return true;
}

bool Trainer::run() {
  install_stop_handlers();
  Loop loop;
  loop.last_progress_step = state_.step;
  loop.last_checkpoint =
      resolve_checkpoint_dir(run_.latest_checkpoint()).empty() ? "" : run_.latest_checkpoint();
  while (state_.step < config_.train.total_steps) {
    if (!step_environments(loop)) return false;
    log_progress(loop, state_.step == config_.train.total_steps);
  }
  finish(loop);
  return true;
}

}  // namespace gin::experiments
