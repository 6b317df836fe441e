#include "algos/toy_envs.h"

#include <algorithm>
#include <cmath>

namespace gin::algos::toy {
namespace {
constexpr double kDt = 0.1;
constexpr double kLaneWidth = 3.5;
constexpr double kSensorRange = 40.0;
constexpr double kLookAhead = 5.0;

double clampd(double v, double lo, double hi) { return std::min(hi, std::max(lo, v)); }
}  // namespace

// ---- LaneKeepingToy ----

Observation LaneKeepingToy::reset(std::uint64_t seed) {
  rng_.seed(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  x_ = 0.0;
  e_ = u(rng_);
  psi_ = 0.3 * u(rng_);
  v_ = 0.5 + 0.5 * u(rng_);
  t_ = 0.0;
  step_ = 0;
  return observe();
}

Observation LaneKeepingToy::observe() const {
  Observation o;
  o.frame.time = t_;
  o.frame.ego.id = 0;
  o.frame.ego.x = x_;
  o.frame.ego.y = e_;
  o.frame.ego.yaw = psi_;
  o.frame.ego.vx = v_ * std::cos(psi_);
  o.frame.ego.vy = v_ * std::sin(psi_);
  o.path = {v_, e_, psi_, e_ + kLookAhead * std::sin(psi_), psi_};
  return o;
}

StepResult LaneKeepingToy::step(const replay::Action& action) {
  const double acc = clampd(action[0], -1.0, 1.0), steer = clampd(action[1], -1.0, 1.0);
  v_ = clampd(v_ + 2.5 * acc * kDt, 0.0, 5.0);
  psi_ = clampd(psi_ + 0.5 * steer * kDt * std::max(v_, 0.5), -1.5, 1.5);
  x_ += v_ * std::cos(psi_) * kDt;
  e_ += v_ * std::sin(psi_) * kDt;
  t_ += kDt;
  ++step_;
  StepResult r;
  r.reward = 0.2 * v_ * std::cos(psi_) - 0.5 * std::abs(e_) - 0.5 * std::abs(psi_);
  r.terminated = std::abs(e_) > 3.0;
  r.truncated = !r.terminated && step_ >= kSteps;
  r.observation = observe();
  return r;
}

// ---- SpeedLimitToy ----

Observation SpeedLimitToy::reset(std::uint64_t seed) {
  rng_.seed(seed);
  x_ = t_ = 0.0;
  v_ = std::uniform_real_distribution<double>(0.0, 1.0)(rng_);
  step_ = 0;
  return observe();
}

Observation SpeedLimitToy::observe() const {
  Observation o;
  o.frame.time = t_;
  o.frame.ego.id = 0;
  o.frame.ego.x = x_;
  o.frame.ego.vx = v_;
  o.path = {v_, 0.0, 0.0, 0.0, 0.0};
  return o;
}

StepResult SpeedLimitToy::step(const replay::Action& action) {
  v_ = clampd(v_ + 0.25 * clampd(action[0], -1.0, 1.0), 0.0, 2.0);
  x_ += v_ * kDt;
  t_ += kDt;
  ++step_;
  StepResult r;
  r.reward = v_;
  r.cost = v_ > kSpeedLimit + 1e-9 ? 1.0 : 0.0;
  r.truncated = step_ >= kSteps;
  r.observation = observe();
  return r;
}

// ---- RouteRiskToy ----

double RouteRiskToy::risk_of(const replay::Action& action) {
  return 0.5 * (clampd(action[0], -1.0, 1.0) + 1.0);
}

Observation RouteRiskToy::reset(std::uint64_t seed) {
  rng_.seed(seed);
  Observation o;
  o.frame.ego.id = 0;
  o.path = {1.0, 0.0, 0.0, 0.0, 0.0};
  return o;
}

StepResult RouteRiskToy::step(const replay::Action& action) {
  const double w = risk_of(action);
  const bool incident = std::bernoulli_distribution(kRiskyProbability)(rng_);
  StepResult r;
  r.reward = 0.6 + 0.4 * w;
  r.cost = kSafeCost * (1.0 - w) + (incident ? w * kRiskyCost : 0.0);
  r.terminated = true;
  r.observation.frame.time = kDt;
  r.observation.frame.ego.id = 0;
  r.observation.frame.ego.x = 1.0;
  r.observation.path = {0.0, 0.0, 0.0, 0.0, 0.0};
  return r;
}

// ---- RareCrashToy ----

Observation RareCrashToy::reset(std::uint64_t seed) {
  rng_.seed(seed);
  step_ = 0;
  return observe();
}

Observation RareCrashToy::observe() const {
  Observation o;
  o.frame.time = step_ * kDt;
  o.frame.ego.id = 0;
  o.frame.ego.x = step_;
  o.path = {static_cast<double>(steps_ - step_) / steps_, 0.0, 0.0, 0.0, 0.0};
  return o;
}

StepResult RareCrashToy::step(const replay::Action&) {
  const bool crash = std::bernoulli_distribution(probability_)(rng_);
  ++step_;
  StepResult r;
  r.reward = crash ? 0.0 : 1.0;
  r.cost = crash ? crash_cost_ : 0.0;
  r.terminated = crash || step_ >= steps_;
  r.observation = observe();
  return r;
}

// ---- InteractingTrafficToy ----

Observation InteractingTrafficToy::reset(std::uint64_t seed) {
  rng_.seed(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  traffic_.clear();
  t_ = 0.0;
  step_ = 0;
  for (int i = 0; i < vehicles_; ++i) {
    Vehicle v;
    v.state.id = i;  // the ego is id 0
    const int lane = static_cast<int>(rng_() % 3);
    v.state.x = i == 0 ? 0.0 : -35.0 + 70.0 * u(rng_);
    v.state.y = (lane - 1) * kLaneWidth;
    v.target_y = v.state.y;
    v.desired_speed = 7.0 + 6.0 * u(rng_);
    v.state.vx = v.desired_speed;
    traffic_.push_back(v);
  }
  return observe();
}

void InteractingTrafficToy::move(Vehicle& v, double acc, double lateral_speed, double dt) const {
  AgentState& s = v.state;
  const double old_vx = s.vx, old_vy = s.vy, old_yaw = s.yaw;
  s.vx = clampd(s.vx + acc * dt, 0.0, 20.0);
  s.vy = lateral_speed;
  s.x += s.vx * dt;
  s.y += s.vy * dt;
  s.ax = (s.vx - old_vx) / dt;
  s.ay = (s.vy - old_vy) / dt;
  s.yaw = std::atan2(s.vy, std::max(s.vx, 0.1));
  s.yaw_rate = (s.yaw - old_yaw) / dt;
}

StepResult InteractingTrafficToy::step(const replay::Action& action) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Car following: the gap to the nearest vehicle ahead in (about) the same lane.
  std::vector<double> accel(traffic_.size(), 0.0), lateral(traffic_.size(), 0.0);
  for (std::size_t i = 1; i < traffic_.size(); ++i) {
    Vehicle& v = traffic_[i];
    double gap = 1e9, lead_speed = v.desired_speed;
    for (std::size_t j = 0; j < traffic_.size(); ++j) {
      if (j == i) continue;
      const double dx = traffic_[j].state.x - v.state.x;
      if (dx > 0 && dx < gap && std::abs(traffic_[j].state.y - v.state.y) < 2.0) {
        gap = dx;
        lead_speed = traffic_[j].state.vx;
      }
    }
    const double desired_gap = 5.0 + 1.2 * v.state.vx;
    double a = 1.0 * (v.desired_speed - v.state.vx);
    if (gap < desired_gap)
      a = std::min(a, 2.0 * (gap - desired_gap) / desired_gap * 4.0 + (lead_speed - v.state.vx));
    accel[i] = clampd(a, -6.0, 2.0);
    // Lane change when blocked (or now and then), to a neighbouring lane.
    if (std::abs(v.state.y - v.target_y) < 0.05 && (gap < desired_gap || u(rng_) < 0.005)) {
      const double lane = std::round(v.state.y / kLaneWidth);
      const double next = lane + ((lane <= -1) ? 1 : (lane >= 1) ? -1 : (u(rng_) < 0.5 ? -1 : 1));
      v.target_y = next * kLaneWidth;
    }
    lateral[i] = clampd(1.5 * (v.target_y - v.state.y), -1.5, 1.5);
  }
  accel[0] = 3.0 * clampd(action[0], -1.0, 1.0);
  lateral[0] = 1.5 * clampd(action[1], -1.0, 1.0);
  for (std::size_t i = 0; i < traffic_.size(); ++i) move(traffic_[i], accel[i], lateral[i], kDt);
  traffic_[0].state.y = clampd(traffic_[0].state.y, -kLaneWidth * 1.5, kLaneWidth * 1.5);
  // Vehicles far behind or ahead of the ego re-enter at the other end (new id).
  for (std::size_t i = 1; i < traffic_.size(); ++i) {
    AgentState& s = traffic_[i].state;
    const double dx = s.x - traffic_[0].state.x;
    if (std::abs(dx) > 60.0) {
      s.x = traffic_[0].state.x - std::copysign(55.0, dx);
      s.id += vehicles_;
    }
  }
  t_ += kDt;
  ++step_;
  StepResult r;
  r.reward = traffic_[0].state.vx / 10.0;
  r.truncated = step_ >= kSteps;
  r.observation = observe();
  return r;
}

Observation InteractingTrafficToy::observe() const {
  Observation o;
  o.frame.time = t_;
  o.frame.ego = traffic_[0].state;
  for (std::size_t i = 1; i < traffic_.size(); ++i) {
    const AgentState& s = traffic_[i].state;
    if (std::hypot(s.x - o.frame.ego.x, s.y - o.frame.ego.y) <= kSensorRange)
      o.frame.agents.push_back(s);
  }
  const AgentState& e = o.frame.ego;
  o.path = {e.vx, e.y, e.yaw, e.y + kLookAhead * std::sin(e.yaw), e.yaw};
  return o;
}

}  // namespace gin::algos::toy
