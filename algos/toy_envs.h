#pragma once
/// Small in-tree environments for the learning tests (no SUMO). They speak the same language as
/// the navigation environment: a Frame (ego + vehicles, world coordinates) and F_k [5] per step,
/// reward, cost, terminated, truncated; so the agents are trained through the same Agent API.
#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include "gin/replay/frame_store.h"
#include "gin/scene.h"

namespace gin::algos::toy {

struct Observation {
  Frame frame;
  replay::PathFeatures path{};
};

struct StepResult {
  Observation observation;
  double reward = 0.0;
  double cost = 0.0;
  bool terminated = false;
  bool truncated = false;
};

/// Common interface of the toys.
class Env {
 public:
  virtual ~Env() = default;
  virtual Observation reset(std::uint64_t seed) = 0;
  virtual StepResult step(const replay::Action& action) = 0;
  virtual int max_steps() const = 0;
};

/// Continuous control: drive along a straight lane (centre y = 0). State: lateral error e,
/// heading error psi, speed v. acc changes v (2.5 m/s^2 at +1, v in [0, 5]), steer changes the
/// heading (0.5 rad/s at +1). Reward per step: 0.2 v cos(psi) - 0.5 |e| - 0.5 |psi|.
/// Episodes: e ~ U(-1, 1), psi ~ U(-0.3, 0.3), v ~ U(0, 1); 50 steps of 0.1 s (truncation);
/// leaving |e| > 3 m terminates. Best return about 40; a random policy scores below 0.
class LaneKeepingToy : public Env {
 public:
  Observation reset(std::uint64_t seed) override;
  StepResult step(const replay::Action& action) override;
  int max_steps() const override { return kSteps; }
  static constexpr int kSteps = 50;

 private:
  Observation observe() const;
  std::mt19937_64 rng_;
  double x_ = 0, e_ = 0, psi_ = 0, v_ = 0, t_ = 0;
  int step_ = 0;
};

/// Constrained: reward v per step, cost 1 per step while v > 1 (speed limit). acc changes v by
/// 0.25 per step (v in [0, 2], starts at U(0, 1) drawn from the seed); 50 steps (truncation).
/// Full throttle returns about 96 at a cost of about 48 per episode; holding v at 1 about 48 at
/// no cost.
class SpeedLimitToy : public Env {
 public:
  Observation reset(std::uint64_t seed) override;
  StepResult step(const replay::Action& action) override;
  int max_steps() const override { return kSteps; }
  static constexpr int kSteps = 50;
  static constexpr double kSpeedLimit = 1.0;

 private:
  Observation observe() const;
  std::mt19937_64 rng_;
  double x_ = 0, v_ = 0, t_ = 0;
  int step_ = 0;
};

/// Risk: one decision per episode, the same kind of cost with different tails. The ego picks a
/// route mix w = (acc + 1) / 2 in [0, 1] (steer is ignored): reward 0.6 + 0.4 w, cost
/// 0.3 (1 - w) + w * 0.5 * Bernoulli(0.5) drawn from the episode's seed; the episode then
/// terminates. The mean cost falls with w (0.30 -> 0.25) while its spread grows (std 0 -> 0.25):
/// a limit of 0.45 on the mean admits every w (the reward-best is w = 1); on CVaR at alpha 0.1
/// (0.25 + 1.755 * 0.25 = 0.69 at w = 1) only w up to about 0.2.
class RouteRiskToy : public Env {
 public:
  Observation reset(std::uint64_t seed) override;
  StepResult step(const replay::Action& action) override;
  int max_steps() const override { return 1; }
  /// The route mix of an action.
  static double risk_of(const replay::Action& action);
  static constexpr double kSafeCost = 0.3;
  static constexpr double kRiskyCost = 0.5;
  static constexpr double kRiskyProbability = 0.5;

 private:
  std::mt19937_64 rng_;
};

/// A rare large cost (a crash): each of `steps` steps, with probability `probability`, costs
/// `crash_cost` and terminates; a step without a crash rewards 1. The episode terminates after
/// `steps` steps (a true end: nothing to bootstrap). The action is ignored. F_k[0] is the
/// fraction of the episode left (1 at the start), so a critic can tell the steps apart.
class RareCrashToy : public Env {
 public:
  RareCrashToy(int steps, double probability, double crash_cost)
      : steps_(steps), probability_(probability), crash_cost_(crash_cost) {}
  Observation reset(std::uint64_t seed) override;
  StepResult step(const replay::Action& action) override;
  int max_steps() const override { return steps_; }

 private:
  Observation observe() const;
  int steps_;
  double probability_, crash_cost_;
  std::mt19937_64 rng_;
  int step_ = 0;
};

/// Synthetic interacting traffic for the prediction loss: vehicles on a 3-lane straight road
/// (lanes 3.5 m apart) with car following (they brake when the gap ahead in their lane closes)
/// and smooth lane changes drawn at random; the ego is one of them, moved by the action
/// (acc, steer as lateral speed). Frames hold every vehicle within 40 m of the ego. 200 steps of
/// 0.1 s (truncation); no reward shaping (reward = ego speed / 10), no cost.
class InteractingTrafficToy : public Env {
 public:
  explicit InteractingTrafficToy(int vehicles = 12) : vehicles_(vehicles) {}
  Observation reset(std::uint64_t seed) override;
  StepResult step(const replay::Action& action) override;
  int max_steps() const override { return kSteps; }
  static constexpr int kSteps = 200;

 private:
  struct Vehicle {
    AgentState state;
    double desired_speed = 10.0;
    double target_y = 0.0;
  };
  Observation observe() const;
  void move(Vehicle& v, double acc, double lateral_speed, double dt) const;
  int vehicles_;
  std::mt19937_64 rng_;
  std::vector<Vehicle> traffic_;  ///< traffic_[0] is the ego
  double t_ = 0;
  int step_ = 0;
};

}  // namespace gin::algos::toy
