#pragma once
/// K navigation environments stepped at the same time (one simulator process each; with
/// env.workers_at environment i connects to address i mod n).
///
/// A request to an environment is sent, and its reply received later: send to several, then
/// receive from each, and their simulators compute concurrently (the batch calls step() and
/// reset() do exactly that). A simulator failure of one environment (SUMO raising, its
/// process lost: envs/navigation_env.h) is that environment's outcome (`error` set, its
/// episode over, the next reset starts a new simulator); the others go on undisturbed. Errors
/// that are not simulator failures (a bug, a bad option) are thrown, after the replies of the
/// other environments of the batch were received.
///
/// Every environment gets the same root seed, so an episode depends on (root seed, episode
/// seed) only, never on which environment of the pool runs it or on the pool's size.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "envs/env_types.h"
#include "envs/navigation_env.h"
#include "gin/options/env.h"

namespace gin::envs {

class EnvPool {
 public:
  struct ResetRequest {
    int env = 0;
    std::uint64_t seed = 0;
    const ScenarioSpec* scenario = nullptr;  ///< null: a random episode
  };
  struct StepRequest {
    int env = 0;
    std::array<double, 2> action{};
  };
  /// A reset's outcome: the first observation, or the simulator's failure (`error`).
  struct ResetOutcome {
    Observation observation;
    std::string error;
    bool ok() const { return error.empty(); }
  };
  /// A step's outcome: the step, or the simulator's failure (`error`; the episode is over).
  struct StepOutcome {
    StepResult result;
    std::string error;
    bool ok() const { return error.empty(); }
  };

  /// Starts `size` (>= 1) environments; throws what NavigationEnv's constructor throws.
  EnvPool(const EnvOptions& options, std::uint64_t root_seed, int size,
          const SimulatorOptions& simulator = {});
  ~EnvPool();
  EnvPool(const EnvPool&) = delete;
  EnvPool& operator=(const EnvPool&) = delete;

  int size() const { return static_cast<int>(envs_.size()); }
  NavigationEnv& env(int i) { return *envs_.at(static_cast<std::size_t>(i)); }
  const NavigationEnv& env(int i) const { return *envs_.at(static_cast<std::size_t>(i)); }

  /// One environment's halves of a reset and a step. A send never throws a simulator
  /// failure: it is kept and returned by the matching receive.
  void send_reset(int env, std::uint64_t seed, const ScenarioSpec* scenario = nullptr);
  ResetOutcome receive_reset(int env);
  void send_step(int env, const std::array<double, 2>& action);
  StepOutcome receive_step(int env);

  /// Batches (each environment at most once): every request is sent, then every reply
  /// received; outcomes in the order of the requests.
  std::vector<ResetOutcome> reset(const std::vector<ResetRequest>& requests);
  std::vector<StepOutcome> step(const std::vector<StepRequest>& requests);

 private:
  std::vector<std::unique_ptr<NavigationEnv>> envs_;
  std::vector<std::string> send_errors_;  ///< per environment: a failed send, until received
};

}  // namespace gin::envs
