// What the agents compute, checked where a plausible mistake would hide: the bootstrap targets
// and the done mask, which parameters each update and each ablation switch trains, the social
// context in the state, and the auxiliary cost from predicted trajectories (paper Eq. 8).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "algos/agent.h"
#include "algos/predicted_hazard.h"
#include "algos/wcsac.h"
#include "tests/fixtures/toy_envs.h"
#include "gin/config.h"
#include "test_configs.h"

namespace {

using namespace gin::algos;
using gin::algos::testing::small_config;

constexpr double kStepCost = 0.5;

enum class End { kTerminated, kTruncated };

/// Plays `steps` uniform steps of one `env` episode into the agent's replay, each with cost
/// kStepCost; the last step is recorded as a terminal or as a time-limit truncation.
void play_episode(Wcsac& agent, toy::Env& env, std::uint64_t seed, int steps, End end) {
  toy::Observation obs = env.reset(seed);
  ActingState acting;
  for (int t = 0; t < steps; ++t) {
    const ActResult act = agent.act(acting, obs.frame, obs.path, ActMode::kUniform);
    const toy::StepResult r = env.step(act.action);
    const bool last = t + 1 == steps;
    agent.observe({obs.frame, obs.path, act.action, r.reward, kStepCost, act.aux_cost,
                   last && end == End::kTerminated, last && end == End::kTruncated,
                   r.observation.frame, r.observation.path});
    obs = r.observation;
  }
}

std::vector<long> all_transitions(Wcsac& agent) {
  std::vector<long> slots;
  for (long s = 0; s < agent.replay().records(); ++s)
    if (agent.replay().has_transition(s)) slots.push_back(s);
  return slots;
}

std::vector<torch::Tensor> snapshot(const std::vector<torch::Tensor>& params) {
  std::vector<torch::Tensor> copy;
  for (const auto& p : params) copy.push_back(p.detach().clone());
  return copy;
}

/// True when any tensor differs from its snapshot.
bool any_changed(const std::vector<torch::Tensor>& before, const std::vector<torch::Tensor>& now) {
  for (std::size_t i = 0; i < before.size(); ++i)
    if (!torch::equal(before[i], now[i])) return true;
  return false;
}

TEST(AgentTargets, TerminalsAreNotBootstrappedTruncationsAre) {
  // InteractingTrafficToy runs 200 steps: the 12-step episodes end only where we say.
  for (const char* name : {"sac", "wcsac", "gin"}) {
    SCOPED_TRACE(name);
    auto agent = make_agent(small_config(name));
    toy::InteractingTrafficToy env(6);
    play_episode(*agent, env, 1, 12, End::kTerminated);
    play_episode(*agent, env, 2, 12, End::kTruncated);
    const auto batch = agent->replay().gather(all_transitions(*agent));
    ASSERT_EQ(batch.size(), 24u);
    // The replay keeps the two flags apart: one terminal, one truncation.
    EXPECT_EQ(batch.terminated.sum().item<float>(), 1.0f);
    EXPECT_EQ(batch.truncated.sum().item<float>(), 1.0f);
    EXPECT_EQ((batch.terminated * batch.truncated).sum().item<float>(), 0.0f);
    const CriticTargets t = agent->critic_targets(batch);
    const bool has_cost = std::string(name) != "sac";
    ASSERT_EQ(t.cost_mean.defined(), has_cost);
    for (int64_t i = 0; i < static_cast<int64_t>(batch.size()); ++i) {
      SCOPED_TRACE(i);
      const float reward = batch.reward[i].item<float>();
      const float q = t.q[i].item<float>();
      if (batch.terminated[i].item<float>() > 0.5f) {
        EXPECT_EQ(q, reward);  // r + gamma * 0 * (...)
        if (has_cost) {
          EXPECT_EQ(t.cost_mean[i].item<float>(), static_cast<float>(kStepCost));
        }
      } else {  // running and truncated rows bootstrap through s'
        EXPECT_GT(std::abs(q - reward), 1e-6f);
        if (has_cost) {
          EXPECT_GT(std::abs(t.cost_mean[i].item<float>() - kStepCost), 1e-6);
        }
      }
    }
  }
}

/// One update of a GIN configuration; reports whether the encoder and the decoder moved.
struct Moved {
  bool encoder = false;
  bool decoder = false;
};
Moved gin_update_moves(const gin::Config& config) {
  auto agent = make_agent(config);
  auto& gin_agent = *agent;
  toy::InteractingTrafficToy env(8);
  play_episode(*agent, env, 3, 40, End::kTruncated);
  const auto encoder = snapshot(gin_agent.networks->encoder->parameters());
  const auto decoder = snapshot(gin_agent.networks->decoder->parameters());
  agent->update();
  return {any_changed(encoder, gin_agent.networks->encoder->parameters()),
          any_changed(decoder, gin_agent.networks->decoder->parameters())};
}

TEST(AgentSwitches, WhatEachGinSwitchTrains) {
  const auto base = small_config("gin");
  // Default: the prediction loss trains encoder and decoder; the RL losses use Z detached.
  const Moved joint = gin_update_moves(base);
  EXPECT_TRUE(joint.encoder);
  EXPECT_TRUE(joint.decoder);
  // prediction: false -> no prediction step: a fixed random encoder, an untouched decoder.
  auto no_prediction = base;
  no_prediction.algo.prediction = false;
  const Moved none = gin_update_moves(no_prediction);
  EXPECT_FALSE(none.encoder);
  EXPECT_FALSE(none.decoder);
  // rl_grad_to_encoder: the critic loss reaches the encoder (here without a prediction loss).
  auto rl_grad = no_prediction;
  rl_grad.algo.rl_grad_to_encoder = true;
  EXPECT_TRUE(gin_update_moves(rl_grad).encoder);
  // freeze_encoder: a pretrained predictor stays as it is.
  auto frozen = base;
  frozen.algo.freeze_encoder = true;
  const Moved kept = gin_update_moves(frozen);
  EXPECT_FALSE(kept.encoder);
  EXPECT_FALSE(kept.decoder);
}

TEST(AgentSwitches, PredictionEveryKthUpdateStepsThePredictorOnlyThen) {
  auto config = small_config("gin");
  config.algo.prediction_every = 3;
  auto agent = make_agent(config);
  auto& gin_agent = *agent;
  toy::InteractingTrafficToy env(8);
  play_episode(*agent, env, 3, 40, End::kTruncated);
  // Updates 0 and 3 step the encoder and decoder; 1 and 2 leave both as they are and still
  // train the actor.
  for (int u = 0; u < 4; ++u) {
    SCOPED_TRACE(u);
    const auto encoder = snapshot(gin_agent.networks->encoder->parameters());
    const auto decoder = snapshot(gin_agent.networks->decoder->parameters());
    const auto actor = snapshot(gin_agent.networks->actor->parameters());
    const gin::algos::UpdateStats stats = agent->update();
    const bool due = u % 3 == 0;
    EXPECT_EQ(stats.has_prediction, due);
    EXPECT_EQ(any_changed(encoder, gin_agent.networks->encoder->parameters()), due);
    EXPECT_EQ(any_changed(decoder, gin_agent.networks->decoder->parameters()), due);
    EXPECT_TRUE(any_changed(actor, gin_agent.networks->actor->parameters()));
  }
}

TEST(AgentSwitches, CriticWarmupHoldsTheActorEntropyAndMultiplier) {
  // train.critic_warmup 2: updates 0 and 1 train the critics only; from update 2 the actor,
  // the entropy weight and kappa learn as well.
  for (const char* name : {"sac", "wcsac", "gin"}) {
    SCOPED_TRACE(name);
    auto config = small_config(name);
    config.train.critic_warmup = 2;
    auto agent = make_agent(config);
    auto& w = *agent;
    toy::InteractingTrafficToy env(8);
    play_episode(*agent, env, 3, 40, End::kTruncated);
    for (int u = 0; u < 4; ++u) {
      SCOPED_TRACE(u);
      const auto actor = snapshot(w.networks->actor->parameters());
      const auto critic = snapshot(w.networks->q->parameters());
      const auto beta = snapshot({w.networks->beta_raw});
      const auto kappa = w.networks->cost ? snapshot({w.networks->kappa_raw}) : std::vector<torch::Tensor>{};
      const auto head_params = [&w] {
        return w.networks->head_parameters();
      };
      const auto head = snapshot(head_params());
      const gin::algos::UpdateStats stats = agent->update();
      const bool learns = u >= 2;
      EXPECT_TRUE(any_changed(critic, w.networks->q->parameters()));
      EXPECT_EQ(any_changed(head, head_params()), learns);
      EXPECT_EQ(any_changed(actor, w.networks->actor->parameters()), learns);
      EXPECT_EQ(any_changed(beta, {w.networks->beta_raw}), learns);
      if (w.networks->cost) {
        EXPECT_EQ(any_changed(kappa, {w.networks->kappa_raw}), learns);
      }
      EXPECT_GT(stats.entropy, -100.0);  // reported in the warm-up too
      EXPECT_EQ(stats.actor_loss != 0.0, learns);
    }
  }
}

TEST(AgentClone, ClonesTheRecordedActionsAndTheirSpread) {
  // Recorded actions tanh(u* + 0.2 e) with a fixed u*: on the recorded states the clone's
  // deterministic action goes to them, and its std (a parameter, from 1) towards the spread of
  // their pre-squash values.
  for (const char* name : {"sac", "gin"}) {
    SCOPED_TRACE(name);
    auto config = small_config(name);
    config.algo.lr = 3e-3;
    auto agent = make_agent(config);
    auto& w = *agent;
    toy::InteractingTrafficToy env(8);
    torch::manual_seed(4);
    const double u0 = 0.4, u1 = -0.3, spread = 0.2;
    toy::Observation obs = env.reset(5);
    std::vector<toy::Observation> seen;
    ActingState acting;
    for (int t = 0; t < 60; ++t) {
      seen.push_back(obs);
      const ActResult act = agent->act(acting, obs.frame, obs.path, ActMode::kUniform);
      const toy::StepResult r = env.step(act.action);
      gin::replay::Action recorded{};
      recorded[0] = std::tanh(u0 + spread * torch::randn({}).item<double>());
      recorded[1] = std::tanh(u1 + spread * torch::randn({}).item<double>());
      agent->observe({obs.frame, obs.path, recorded, r.reward, 0.0, act.aux_cost, false, t == 59,
                      r.observation.frame, r.observation.path});
      obs = r.observation;
    }
    // GIN's encoder learns to predict in the clone (its first update is a prediction step).
    const bool gin = std::string(name) == "gin";
    const auto encoder = gin ? snapshot(w.networks->encoder->parameters()) : std::vector<torch::Tensor>{};
    double first = 0.0, last = 0.0;
    for (int k = 0; k < 600; ++k) {
      const double mse = agent->clone_update();
      if (k == 0) first = mse;
      last = mse;
    }
    EXPECT_LT(last, 0.5 * first);
    if (gin) {
      EXPECT_TRUE(any_changed(encoder, w.networks->encoder->parameters()));
    }
    const torch::Tensor std = w.networks->actor->log_std_param.exp();
    for (int j = 0; j < 2; ++j) {
      EXPECT_GT(std[j].item<float>(), 0.1f) << j;
      EXPECT_LT(std[j].item<float>(), 0.4f) << j;
    }
    // The deterministic actions on the recorded states, in order (the same history windows).
    ActingState again;
    double mean0 = 0.0, mean1 = 0.0;
    for (const auto& o : seen) {
      const ActResult a = agent->act(again, o.frame, o.path, ActMode::kDeterministic);
      mean0 += a.action[0] / seen.size();
      mean1 += a.action[1] / seen.size();
    }
    EXPECT_NEAR(mean0, std::tanh(u0), 0.1);
    EXPECT_NEAR(mean1, std::tanh(u1), 0.1);
  }
}

/// `steps` uniform steps of one episode, each with reward `reward`, recorded as demonstrations
/// or not; the last step is a truncation.
void play_marked(Wcsac& agent, toy::Env& env, std::uint64_t seed, int steps, double reward,
                 bool demonstration) {
  toy::Observation obs = env.reset(seed);
  ActingState acting;
  for (int t = 0; t < steps; ++t) {
    const ActResult act = agent.act(acting, obs.frame, obs.path, ActMode::kUniform);
    const toy::StepResult r = env.step(act.action);
    Transition tr{obs.frame, obs.path, act.action, reward, 0.0, act.aux_cost, false,
                  t + 1 == steps, r.observation.frame, r.observation.path};
    tr.demonstration = demonstration;
    agent.observe(tr);
    obs = r.observation;
  }
}

TEST(AgentDemonstrations, EveryBatchDrawsTheDemonstrationShare) {
  for (const char* name : {"sac", "gin"}) {
    SCOPED_TRACE(name);
    auto config = small_config(name);
    config.train.warmup_policy = gin::WarmupPolicy::rule;
    config.train.random_steps = 30;
    config.train.demo_share = 0.25;  // 8 of the batch of 32
    auto agent = make_agent(config);
    auto& wcsac = *agent;
    ASSERT_NE(wcsac.demonstrations(), nullptr);
    toy::InteractingTrafficToy env(8);
    play_marked(*agent, env, 1, 30, 1.0, true);    // the expert's: reward 1
    play_marked(*agent, env, 2, 200, 0.0, false);  // the learner's: reward 0
    EXPECT_EQ(wcsac.demonstrations()->transitions(), 30);
    EXPECT_EQ(agent->replay().transitions(), 230);  // the replay keeps both
    for (int k = 0; k < 3; ++k) {
      const auto batch = wcsac.sample_batch();
      ASSERT_EQ(batch.size(), 32u);
      // The first 8 are the store's (all the expert's); the rest the replay's, where the
      // expert's steps are 30 of 230.
      EXPECT_EQ(batch.reward.slice(0, 0, 8).sum().item<float>(), 8.0f);
    }
    agent->update();  // trains on such a batch
    // The demonstrations travel with the checkpoint's replay.
    const std::string dir =
        (std::filesystem::temp_directory_path() / ("gin_demo_ckpt_" + std::string(name)))
            .string();
    agent->save(dir, true);
    auto back = make_agent(config);
    back->load(dir);
    EXPECT_EQ(back->demonstrations()->transitions(), 30);
    std::filesystem::remove_all(dir);
  }
  // Without the option there is no store and no demonstration in the batches.
  auto plain = make_agent(small_config("sac"));
  EXPECT_EQ(plain->demonstrations(), nullptr);
}

/// The deterministic action after acting on `frames` from the start of an episode.
gin::replay::Action act_on(Wcsac& agent, const std::vector<gin::Frame>& frames) {
  const gin::replay::PathFeatures path{5.0, 0.0, 0.0, 0.0, 0.0};
  ActingState acting;
  ActResult last;
  for (const auto& f : frames) last = agent.act(acting, f, path, ActMode::kDeterministic);
  return last.action;
}

/// Four frames (H 4): the ego along +x at 5 m/s; vehicle 2 ends 10 m ahead and 3.5 m to the
/// left of it, either keeping that place all along (5 m/s) or arriving there at 10 m/s.
std::vector<gin::Frame> neighbour_history(bool moving) {
  std::vector<gin::Frame> frames(4);
  for (int t = 0; t < 4; ++t) {
    gin::Frame& f = frames[t];
    f.time = 0.1 * t;
    f.ego.id = 0;
    f.ego.x = 0.5 * t;
    f.ego.vx = 5.0;
    gin::AgentState other;
    other.id = 2;
    other.x = moving ? 11.5 - (3 - t) * 1.0 : 10.0 + 0.5 * t;  // both at 11.5 m at t = 3
    other.y = 3.5;
    other.vx = moving ? 10.0 : 5.0;
    f.agents.push_back(other);
  }
  return frames;
}

TEST(AgentState, GinStateReadsTheSocialContextNotOnlyPositions) {
  // Both histories end with vehicle 2 at the same place relative to the ego; only its past
  // (what the encoder sees) differs. DAP's input is [Z, x, y]: without Z the two states agree.
  auto agent = make_agent(small_config("gin"));
  const auto standing = neighbour_history(false);
  const auto moving = neighbour_history(true);
  ASSERT_DOUBLE_EQ(standing.back().agents[0].x - standing.back().ego.x,
                   moving.back().agents[0].x - moving.back().ego.x);
  EXPECT_EQ(act_on(*agent, standing), act_on(*agent, standing));
  EXPECT_NE(act_on(*agent, standing), act_on(*agent, moving));
}

// ---- Auxiliary cost from predicted trajectories (Eq. 8) ----

constexpr int kHorizon = 24;

/// Ego at (100, 50) heading north at 5 m/s; vehicle 3 far away at (130, 10); vehicle 7 at
/// (110, 70) heading west. Slots: 0 ego, 1 -> id 3, 2 -> id 7 (frame.agents lists 7 first).
struct HazardScene {
  gin::Frame frame;
  torch::Tensor valid = torch::tensor({1.0f, 1.0f, 1.0f, 0.0f});
  torch::Tensor ids = torch::tensor({0L, 3L, 7L, -1L});
  torch::Tensor predicted = torch::zeros({4, kHorizon, 2});  ///< ego frame
};

HazardScene hazard_scene(bool seven_crosses) {
  HazardScene s;
  s.frame.ego.id = 0;
  s.frame.ego.x = 100.0;
  s.frame.ego.y = 50.0;
  s.frame.ego.yaw = M_PI / 2;
  s.frame.ego.vy = 5.0;
  gin::AgentState seven;
  seven.id = 7;
  seven.x = 110.0;
  seven.y = 70.0;
  seven.yaw = M_PI;
  seven.vx = -5.0;
  gin::AgentState three;
  three.id = 3;
  three.x = 130.0;
  three.y = 10.0;
  s.frame.agents = {seven, three};
  // Ego frame of a north-facing ego at (100, 50): x_e = Y - 50, y_e = -(X - 100).
  auto p = s.predicted.accessor<float, 3>();
  for (int k = 0; k < kHorizon; ++k) {
    const float d = static_cast<float>(k + 1);
    p[0][k][0] = d;       // the ego goes straight on: world (100, 50 + d)
    p[1][k][0] = -40.0f;  // vehicle 3 stays at world (130, 10)
    p[1][k][1] = -30.0f;
    if (seven_crosses) {  // west along y = 70, across the ego's path: world (110 - d, 70)
      p[2][k][0] = 20.0f;
      p[2][k][1] = -(10.0f - d);
    } else {  // north along x = 110, beside the ego's path: world (110, 70 + d)
      p[2][k][0] = 20.0f + d;
      p[2][k][1] = -10.0f;
    }
  }
  return s;
}

TEST(AgentAuxCost, PredictedPathsAreTakenToWorldAndMatchedById) {
  const HazardScene s = hazard_scene(true);
  const auto scene = predicted_scene(s.frame, s.predicted, s.valid, s.ids, gin::FeatureOptions{});
  ASSERT_EQ(scene.ids, (std::vector<std::int64_t>{3, 7}));
  ASSERT_EQ(scene.paths.size(), 2u);
  ASSERT_EQ(scene.ego_path.size(), static_cast<std::size_t>(kHorizon + 1));
  EXPECT_NEAR(scene.ego_path.front().y, 50.0, 1e-9);  // starts at the current position
  EXPECT_NEAR(scene.ego_path.back().x, 100.0, 1e-5);
  EXPECT_NEAR(scene.ego_path.back().y, 74.0, 1e-5);
  EXPECT_NEAR(scene.paths[1].front().x, 110.0, 1e-9);  // vehicle 7's own position
  EXPECT_NEAR(scene.paths[1].back().x, 86.0, 1e-5);
  EXPECT_NEAR(scene.paths[1].back().y, 70.0, 1e-5);
  EXPECT_NEAR(scene.paths[0].back().x, 130.0, 1e-5);
  EXPECT_NEAR(scene.paths[0].back().y, 10.0, 1e-5);
  EXPECT_NEAR(scene.boxes[1].center.x, 110.0, 1e-9);
  EXPECT_NEAR(scene.boxes[1].center.y, 70.0, 1e-9);
}

TEST(AgentAuxCost, HazardFiresOnCrossingPredictionsOnlyWithBoxesApart) {
  const gin::FeatureOptions f;
  // The boxes are more than 20 m apart: only the predicted paths can meet.
  const HazardScene crossing = hazard_scene(true);
  EXPECT_TRUE(
      predicted_hazard(crossing.frame, crossing.predicted, crossing.valid, crossing.ids, f));
  const HazardScene parallel = hazard_scene(false);
  EXPECT_FALSE(
      predicted_hazard(parallel.frame, parallel.predicted, parallel.valid, parallel.ids, f));
  // Slot 2 empty: vehicle 7 is not considered.
  HazardScene without = hazard_scene(true);
  without.valid[2] = 0.0f;
  EXPECT_FALSE(predicted_hazard(without.frame, without.predicted, without.valid, without.ids, f));
}

TEST(AgentAuxCost, ActingHazardIsEq8OnTheAgentsOwnPredictions) {
  // The hazard act() reports is predicted_hazard() on the trajectories its ActResult::prediction
  // shows (the decoder rollout of the acting window, in the ego frame), in dense toy traffic
  // where some steps fire and some do not.
  auto config = small_config("gin");
  config.algo.aux_cost_start = 0;
  auto agent = make_agent(config);
  toy::InteractingTrafficToy env(16);
  int fired = 0, quiet = 0;
  for (std::uint64_t episode = 0; episode < 4; ++episode) {
    toy::Observation obs = env.reset(40 + episode);
    ActingState acting(/*record_prediction=*/true);
    for (int t = 0; t < 40; ++t) {
      const ActResult act = agent->act(acting, obs.frame, obs.path, ActMode::kDeterministic);
      ASSERT_TRUE(act.prediction.has_value());
      const ActingPrediction& p = *act.prediction;
      const auto n = static_cast<int64_t>(p.ids.size());
      torch::Tensor predicted = torch::zeros({n, config.features.horizon, 2});
      for (int64_t k = 0; k < n; ++k)
        for (int s = 0; s < config.features.horizon; ++s) {
          predicted[k][s][0] = p.future[k][s + 1].x;
          predicted[k][s][1] = p.future[k][s + 1].y;
        }
      const bool expected = predicted_hazard(obs.frame, predicted, torch::ones({n}),
                                             torch::tensor(p.ids), config.features);
      ASSERT_EQ(act.hazard, expected) << "episode " << episode << " step " << t;
      (act.hazard ? fired : quiet) += 1;
      const toy::StepResult r = env.step(act.action);
      obs = r.observation;
    }
  }
  EXPECT_GT(fired, 0);
  EXPECT_GT(quiet, 0);
}

/// A scene whose boxes overlap (the hazard fires whatever is predicted), two steps of it.
struct OverlapSteps {
  gin::Frame frame, next;
  gin::replay::PathFeatures path{5, 0, 0, 0, 0};
};
OverlapSteps overlap_steps(double t0) {
  OverlapSteps s;
  s.frame.time = t0;
  s.frame.ego.id = 0;
  s.frame.ego.vx = 5.0;
  gin::AgentState other;
  other.id = 4;
  other.x = 1.0;
  other.vx = 5.0;
  s.frame.agents.push_back(other);
  s.next = s.frame;
  s.next.time = t0 + 0.1;
  return s;
}

TEST(AgentAuxCost, AuxCostOffNeverAddsTheHazard) {
  auto config = small_config("gin");
  config.algo.aux_cost = false;
  config.algo.aux_cost_start = 0;
  auto agent = make_agent(config);
  const OverlapSteps s = overlap_steps(0.0);
  ActingState acting;
  const auto act = agent->act(acting, s.frame, s.path, ActMode::kDeterministic);
  EXPECT_FALSE(act.hazard);
  EXPECT_EQ(act.aux_cost, 0.0);
  agent->observe(
      {s.frame, s.path, act.action, 0.0, 2.0, act.aux_cost, false, true, s.next, s.path});
  EXPECT_FLOAT_EQ(agent->replay().gather({0}).cost[0].item<float>(), 2.0f);
}

TEST(AgentAuxCost, StartStepCountsAcrossAResume) {
  // aux_cost_start 6: steps 0..5 carry no hazard cost, step 6 on do, also after save + load at 5.
  const std::string dir = ::testing::TempDir() + "/gin_aux_start_resume";
  std::filesystem::remove_all(dir);
  auto config = small_config("gin");
  config.algo.aux_cost_start = 6;
  config.algo.aux_cost_value = 0.75;
  auto first = make_agent(config);
  ActingState acting;
  for (int t = 0; t < 5; ++t) {
    const OverlapSteps s = overlap_steps(0.1 * t);
    const auto act = first->act(acting, s.frame, s.path, ActMode::kDeterministic);
    EXPECT_EQ(act.aux_cost, 0.0) << "step " << t;
    first->observe(
        {s.frame, s.path, act.action, 0.0, 0.0, act.aux_cost, false, false, s.next, s.path});
  }
  first->save(dir, /*with_replay=*/true);
  auto resumed = make_agent(config);
  resumed->load(dir);
  ASSERT_EQ(resumed->env_steps(), 5);
  acting.reset();
  const OverlapSteps s5 = overlap_steps(0.5);
  const auto at5 = resumed->act(acting, s5.frame, s5.path, ActMode::kDeterministic);
  EXPECT_EQ(at5.aux_cost, 0.0);  // env step 5 < 6
  resumed->observe(
      {s5.frame, s5.path, at5.action, 0.0, 0.0, at5.aux_cost, false, false, s5.next, s5.path});
  const OverlapSteps s6 = overlap_steps(0.6);
  const auto at6 = resumed->act(acting, s6.frame, s6.path, ActMode::kDeterministic);
  EXPECT_TRUE(at6.hazard);
  EXPECT_DOUBLE_EQ(at6.aux_cost, 0.75);
  std::filesystem::remove_all(dir);
}

// algo.init_entropy_weight is beta itself, as its documentation says (it once was the raw
// parameter, so the default 0.69 started beta at softplus(0.69) = 1.10 instead of the
// authors' softplus(0) = 0.69).
TEST(AgentOptions, InitialEntropyWeightIsBetaItself) {
  for (const std::string name : {"sac", "wcsac", "gin"})
    for (const double beta0 : {0.05, 0.6931471805599453, 2.0}) {
      auto config = small_config(name);
      config.algo.init_entropy_weight = beta0;
      auto agent = make_agent(config);
      const auto& sac = *agent;
      const double beta = torch::softplus(sac.networks->beta_raw).item<double>();
      EXPECT_NEAR(beta, beta0, 1e-6 * beta0) << name;
    }
  auto config = small_config("sac");
  EXPECT_NEAR(
      torch::softplus(make_agent(config)->networks->beta_raw).item<double>(),
      std::log(2.0), 1e-6)
      << "the default starts beta at softplus(0)";
}

}  // namespace
