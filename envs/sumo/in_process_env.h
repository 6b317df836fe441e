#pragma once
/// The SUMO navigation environment run in this process on libsumo: what the simulator worker
/// process (envs/worker/gin_env_worker.cpp) runs behind gin::envs::NavigationEnv, whose
/// documentation (envs/navigation_env.h) describes the episode, traffic, collisions and
/// coordinates. Code outside envs/ uses NavigationEnv, never this class.
///
/// libsumo runs one simulation per process: constructing a second InProcessEnv while one is
/// alive throws gin::SimulationError. A SUMO fault that cannot be unwound (an assertion whose
/// frames carry no unwind entries, a segmentation fault) ends the process. Not thread-safe.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "envs/env.h"

namespace gin::envs {

/// The Env API (envs/env.h) on libsumo in this process.
class InProcessEnv final : public Env {
 public:
  /// Loads the network (env.net_file, or default_net_file() when empty) and checks options.
  /// Throws gin::SimulationError when another environment is alive in this process,
  /// gin::DataError when the network cannot be loaded.
  explicit InProcessEnv(const EnvOptions& options, std::uint64_t root_seed);
  ~InProcessEnv() override;

  Observation reset(std::uint64_t seed) override;
  Observation reset(std::uint64_t seed, const ScenarioSpec& scenario) override;
  StepResult step(const std::array<double, 2>& action) override;
  int live_npc_count() const override;
  std::vector<AgentState> npc_states() const override;

 private:
  void arm_fault(int at_step, FaultKind kind) override;
  /// derive_seed(derive_seed(root_seed, "env"), seed), and SUMO's --seed from it.
  std::uint64_t episode_seed(std::uint64_t seed) const;
  std::string sumo_seed(std::uint64_t seed) const;
  void index_edges();
  void setup_vehicle_types();
  /// One random start/goal draw; false when it gives no usable route.
  bool try_random_route(LanePath* path, double* length);
  void choose_route(const ScenarioSpec& scenario);
  void insert_ego(const ScenarioSpec& scenario);
  /// Hands the ego's pose to SUMO (moveToXY) as env.ego_placement says.
  void place_ego();
  /// Moves the ego, steps SUMO, updates the traffic; returns the NPC SUMO saw colliding with
  /// the ego (-1: none). SUMO's errors pass.
  std::int64_t advance(const std::array<double, 2>& action, double time);
  /// The vehicle the ego's box overlaps (nearest); nullptr if none. `sumo_only`: SUMO saw a
  /// collision with the ego (`sumo_collision_with` >= 0) where no box overlaps.
  const AgentState* find_collision(const AgentState& ego, std::int64_t sumo_collision_with,
                                   bool* sumo_only) const;
  /// Sets the step's end reason, cost, terminated and truncated.
  void end_reason(StepResult& r, const AgentState* hit) const;
  double reward(const StepResult& r, const std::array<double, 2>& action);
  Observation observe(double time);

  struct Impl;  // envs/sumo/in_process_impl.h
  std::unique_ptr<Impl> impl_;
  int npc_collisions_ = 0;  ///< between NPCs in the last step
};

}  // namespace gin::envs
