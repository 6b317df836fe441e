#include "envs/env_pool.h"

#include <exception>

#include "gin/error.h"

namespace gin::envs {

EnvPool::EnvPool(const EnvOptions& options, std::uint64_t root_seed, int size,
                 const SimulatorOptions& simulator) {
  GIN_CHECK(size >= 1, "an environment pool needs at least one environment, got " << size);
  // Launched together, then awaited: the simulators load their networks at the same time.
  for (int i = 0; i < size; ++i) {
    SimulatorOptions own = simulator;
    own.env_index = i;  // env.workers_at: environment i uses address i mod n
    envs_.push_back(
        std::make_unique<NavigationEnv>(options, root_seed, own, NavigationEnv::Start::kDeferred));
  }
  for (auto& env : envs_) env->finish_start();
  send_errors_.resize(envs_.size());
}

EnvPool::~EnvPool() = default;

namespace {

/// A send's simulator failure is kept in `failed` for the matching receive.
template <class Send>
void keep_send_error(std::string& failed, Send send) {
  try {
    send();
  } catch (const SimulationError& e) {
    failed = e.what();
  }
}

/// The outcome of a receive: a kept send failure, the simulator's failure, or `receive()`'s
/// value in `Outcome::*field`.
template <class Outcome, class Value, class Receive>
Outcome receive_outcome(std::string& failed, Value Outcome::*field, Receive receive) {
  Outcome out;
  if (!failed.empty()) {
    out.error = std::move(failed);
    failed.clear();
    return out;
  }
  try {
    out.*field = receive();
  } catch (const SimulationError& e) {
    out.error = e.what();
  }
  return out;
}

}  // namespace

void EnvPool::send_reset(int i, std::uint64_t seed, const ScenarioSpec* scenario) {
  keep_send_error(send_errors_.at(static_cast<std::size_t>(i)),
                  [&] { env(i).send_reset(seed, scenario); });
}

EnvPool::ResetOutcome EnvPool::receive_reset(int i) {
  return receive_outcome(send_errors_.at(static_cast<std::size_t>(i)), &ResetOutcome::observation,
                         [&] { return env(i).receive_reset(); });
}

void EnvPool::send_step(int i, const std::array<double, 2>& action) {
  keep_send_error(send_errors_.at(static_cast<std::size_t>(i)), [&] { env(i).send_step(action); });
}

EnvPool::StepOutcome EnvPool::receive_step(int i) {
  return receive_outcome(send_errors_.at(static_cast<std::size_t>(i)), &StepOutcome::result,
                         [&] { return env(i).receive_step(); });
}

namespace {

/// Runs `receive(k)` for every k, keeps the first exception that is not a simulator failure
/// and rethrows it once every reply is in (a half-received batch would leave replies pending).
template <class Outcome, class Receive>
std::vector<Outcome> receive_all(std::size_t n, Receive receive) {
  std::vector<Outcome> out(n);
  std::exception_ptr first_error;
  for (std::size_t k = 0; k < n; ++k) {
    try {
      out[k] = receive(k);
    } catch (...) {
      if (!first_error) first_error = std::current_exception();
    }
  }
  if (first_error) std::rethrow_exception(first_error);
  return out;
}

}  // namespace

std::vector<EnvPool::ResetOutcome> EnvPool::reset(const std::vector<ResetRequest>& requests) {
  for (const auto& r : requests) send_reset(r.env, r.seed, r.scenario);
  return receive_all<ResetOutcome>(requests.size(),
                                   [&](std::size_t k) { return receive_reset(requests[k].env); });
}

std::vector<EnvPool::StepOutcome> EnvPool::step(const std::vector<StepRequest>& requests) {
  for (const auto& r : requests) send_step(r.env, r.action);
  return receive_all<StepOutcome>(requests.size(),
                                  [&](std::size_t k) { return receive_step(requests[k].env); });
}

}  // namespace gin::envs
