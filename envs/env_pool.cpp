#include "envs/env_pool.h"

#include <exception>

#include "gin/error.h"

namespace gin::envs {

EnvPool::EnvPool(const EnvOptions& options, std::uint64_t root_seed, int size,
                 const SimulatorOptions& simulator) {
  GIN_CHECK(size >= 1, "an environment pool needs at least one environment, got " << size);
  for (int i = 0; i < size; ++i)
    envs_.push_back(std::make_unique<NavigationEnv>(options, root_seed, simulator));
  send_errors_.resize(envs_.size());
}

EnvPool::~EnvPool() = default;

void EnvPool::send_reset(int i, std::uint64_t seed, const ScenarioSpec* scenario) {
  try {
    env(i).send_reset(seed, scenario);
  } catch (const SimulationError& e) {
    send_errors_.at(static_cast<std::size_t>(i)) = e.what();
  }
}

EnvPool::ResetOutcome EnvPool::receive_reset(int i) {
  ResetOutcome out;
  std::string& failed = send_errors_.at(static_cast<std::size_t>(i));
  if (!failed.empty()) {
    out.error = std::move(failed);
    failed.clear();
    return out;
  }
  try {
    out.observation = env(i).receive_reset();
  } catch (const SimulationError& e) {
    out.error = e.what();
  }
  return out;
}

void EnvPool::send_step(int i, const std::array<double, 2>& action) {
  try {
    env(i).send_step(action);
  } catch (const SimulationError& e) {
    send_errors_.at(static_cast<std::size_t>(i)) = e.what();
  }
}

EnvPool::StepOutcome EnvPool::receive_step(int i) {
  StepOutcome out;
  std::string& failed = send_errors_.at(static_cast<std::size_t>(i));
  if (!failed.empty()) {
    out.error = std::move(failed);
    failed.clear();
    return out;
  }
  try {
    out.result = env(i).receive_step();
  } catch (const SimulationError& e) {
    out.error = e.what();
  }
  return out;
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
