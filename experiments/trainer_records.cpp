// The training run's records: the train.csv rows, the evaluations (eval.csv, the best
// checkpoint), the latest checkpoint, the progress lines and the final eval.json.
#include "experiments/trainer.h"

#include <unistd.h>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "algos/agent.h"
#include "algos/wcsac.h"
#include "envs/env_pool.h"
#include "experiments/trainer_state.h"
#include "gin/io/atomic_file.h"
#include "experiments/simulators.h"

namespace gin::experiments {
namespace fs = std::filesystem;
namespace {

using Clock = std::chrono::steady_clock;

/// Progress lines into a log file or a pipe (stderr not a terminal): at most every 30 s, or at
/// each 5 % of the run.
constexpr double kLoggedProgressSeconds = 30.0;
constexpr double kLoggedProgressShare = 0.05;
/// A change of the steps/s by more than this factor restarts the ETA's smoothing.
constexpr double kRateJump = 3.0;

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = static_cast<long>(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  return buf;
}

}  // namespace

void Trainer::write_episode_row(Loop& loop, Slot& slot, EndReason reason) {
  EpisodeSummary& e = slot.summary;
  const algos::UpdateStats& s = loop.stats;
  e.reason = reason;
  train_log_.append({std::to_string(slot.episode),
                     std::to_string(state_.step),
                     num(e.episode_return),
                     num(e.cost),
                     num(slot.aux_cost),
                     num(e.distance),
                     std::to_string(e.steps),
                     e.success ? "1" : "0",
                     e.collision ? "1" : "0",
                     config::name_of(reason),
                     num(s.q_loss),
                     num(s.actor_loss),
                     num(s.cost_mean_loss),
                     num(s.cost_variance_loss),
                     num(loop.prediction_loss),
                     num(loop.prediction_ade),
                     num(s.q_mean),
                     num(s.qc_mean),
                     num(s.cvar_mean),
                     num(s.kappa),
                     num(s.cvar_weight),
                     num(s.beta),
                     num(s.entropy),
                     num(s.lr)});
  state_.train_rows += 1;
  state_.episode += 1;
  loop.last_episode = e;
}

void Trainer::checkpoint(Loop& loop) {
  state_.env_episodes.clear();
  for (const auto& slot : slots_) state_.env_episodes.push_back(slot->episode);
  write_checkpoint(run_.latest_checkpoint(), *agent_, state_, config_.train.save_replay);
  loop.last_checkpoint_step = state_.step;
  loop.last_checkpoint = run_.latest_checkpoint();
  spdlog::info("checkpoint at step {} ({} transitions in the replay, {} updates) -> {}",
               state_.step, agent_->replay().transitions(), agent_->updates(),
               loop.last_checkpoint);
}

EvaluationResult Trainer::run_evaluation() {
  if (!eval_pool_) {
    eval_pool_ = std::make_unique<envs::EnvPool>(
        config_.env, config_.seed, std::min(config_.train.envs, config_.eval.episodes),
        simulator_options((fs::path(run_.root) / "sumo.log").string()));
  }
  const EvaluationResult r = evaluate(*agent_, *eval_pool_, config_, config_.eval.episodes);
  std::vector<std::string> row{std::to_string(state_.step), std::to_string(r.metrics.episodes)};
  for (const auto& [name, v] : metric_list(r.metrics)) {
    row.push_back(num(v.mean));
    row.push_back(num(v.std));
  }
  row.push_back(r.has_prediction ? num(r.ade) : "");
  row.push_back(r.has_prediction && r.fde > 0 ? num(r.fde) : "");
  eval_log_.append(row);
  state_.eval_rows += 1;
  spdlog::info("eval at step {}: {}{}{}; {}", state_.step, format_metrics_line(r.metrics),
               r.has_prediction ? fmt::format(" ade={:.3f}", r.ade) : std::string(),
               r.sim_error_episodes > 0
                   ? fmt::format(" ({} episodes lost to sim_error)", r.sim_error_episodes)
                   : std::string(),
               format_collision_counts(count_collisions(r.episodes)));
  const double success = r.metrics.success_rate.mean, distance = r.metrics.distance.mean;
  if (success > state_.best_success ||
      (success == state_.best_success && distance > state_.best_distance)) {
    state_.best_success = success;
    state_.best_distance = distance;
    write_checkpoint(run_.best_checkpoint(), *agent_, state_, false);
    spdlog::info("new best checkpoint: success {:.3f}, distance {:.1f} m", success, distance);
  }
  return r;
}

void Trainer::log_progress(Loop& loop, bool force) {
  const auto now = Clock::now();
  const double window = std::chrono::duration<double>(now - loop.last_progress).count();
  // Every progress_seconds on a terminal; into a file or a pipe at most every
  // kLoggedProgressSeconds or each kLoggedProgressShare of the run, whichever comes first; and
  // once at the last step (so that every run logs its rate).
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  const long total_steps = config_.train.total_steps;
  const long share = std::max(1L, static_cast<long>(kLoggedProgressShare * total_steps));
  const bool crossed_share = state_.step / share != loop.last_progress_step / share;
  const double interval = terminal ? config_.log.progress_seconds
                                   : std::max(config_.log.progress_seconds, kLoggedProgressSeconds);
  if (!force && window < interval &&
      !(!terminal && crossed_share && window >= config_.log.progress_seconds))
    return;
  const long total = config_.train.total_steps;
  const double recent = (state_.step - loop.last_progress_step) / std::max(window, 1e-9);
  loop.last_progress = now;
  loop.last_progress_step = state_.step;
  // The ETA follows the recent rate: the random phase before update_after runs two orders
  // of magnitude faster than training, so a whole-run average would promise minutes. The
  // smoothing restarts when the rate changes by more than kRateJump (the warm-up's end), so
  // that the first lines of training do not carry the warm-up's rate.
  const bool jump = loop.smoothed_rate < 0 || recent > kRateJump * loop.smoothed_rate ||
                    recent * kRateJump < loop.smoothed_rate;
  loop.smoothed_rate = jump ? recent : 0.7 * loop.smoothed_rate + 0.3 * recent;
  const double rate = loop.smoothed_rate;
  spdlog::info(
      "step {}/{} ({:.1f}%) {:.1f} steps/s ETA {} | episodes {} last return {:.2f} "
      "cost {:.2f} {} | best eval success {:.2f}",
      state_.step, total, 100.0 * state_.step / total, rate,
      format_duration((total - state_.step) / std::max(rate, 1e-9)), state_.episode,
      loop.last_episode.episode_return, loop.last_episode.cost,
      loop.last_episode.reason == EndReason::none ? "-" : config::name_of(loop.last_episode.reason),
      std::max(0.0, loop.last_success));
}

void Trainer::finish(Loop& loop) {
  for (auto& slot : slots_)  // the episodes the step budget cut
    if (slot->summary.steps > 0) write_episode_row(loop, *slot, EndReason::budget_end);
  EvaluationResult final_eval =
      loop.last_eval_step == state_.step ? loop.last_eval : run_evaluation();
  if (loop.last_checkpoint_step != state_.step) checkpoint(loop);
  io::write_file_atomic(run_.eval_json(),
                        evaluation_json(final_eval, state_.step, run_.latest_checkpoint()));
  spdlog::info(
      "training finished: {} steps, {} episodes, {} SUMO faults (episodes ended as "
      "sim_error); run in {}",
      state_.step, state_.episode, state_.sim_faults, run_.root);
}

}  // namespace gin::experiments
