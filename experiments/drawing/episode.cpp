#include "experiments/drawing/episode.h"

#include <torch/torch.h>

#include <cmath>

#include "algos/agent.h"
#include "algos/wcsac.h"
#include "envs/navigation_env.h"
#include "experiments/run_dir.h"
#include "experiments/trainer.h"
#include "gin/error.h"
#include "gin/geometry/box.h"
#include "gin/seed.h"

namespace gin::drawing {

LoadedPolicy::LoadedPolicy() = default;
LoadedPolicy::~LoadedPolicy() = default;
LoadedPolicy::LoadedPolicy(LoadedPolicy&&) noexcept = default;

LoadedPolicy load_policy(const std::string& run_or_checkpoint) {
  LoadedPolicy p;
  std::string checkpoint;
  const auto run =
      experiments::RunDirectory::from_run_or_checkpoint(run_or_checkpoint, &checkpoint);
  p.config = load_config(run.config());
  p.checkpoint = experiments::resolve_checkpoint_dir(checkpoint);
  if (p.checkpoint.empty())
    throw CheckpointError(checkpoint + ": not a complete checkpoint (no runner.yaml)");
  torch::set_num_threads(p.config.train.threads);
  torch::manual_seed(derive_seed(p.config.seed, "torch_global"));
  p.agent = algos::make_agent(p.config);
  p.agent->load(p.checkpoint);
  return p;
}

std::uint64_t evaluation_episode_seed(const Config& config, int k) {
  // The same derivation as experiments/trainer.cpp's evaluation episodes.
  return derive_seed(derive_seed(config.seed, "eval"), static_cast<std::uint64_t>(k));
}

Vec2 ego_to_world(const AgentState& ego, Vec2 p) {
  const double c = std::cos(ego.yaw), s = std::sin(ego.yaw);
  return {ego.x + c * p.x - s * p.y, ego.y + s * p.x + c * p.y};
}

namespace {

/// Fills the prediction (GIN) and the Eq. 8 view of `step` from what the agent returned when it
/// acted on its frame.
void capture(const algos::ActResult& act, const Config& config, RecordedStep& step) {
  const auto& f = config.features;
  const Frame& frame = step.frame;
  const auto ego_box = geometry::hazard_box(frame.ego, f.eps_length, f.eps_width, f.margin_speed);
  std::vector<geometry::OrientedBox> boxes;
  std::vector<Polyline> paths;
  if (act.prediction) {
    const algos::ActingPrediction& p = *act.prediction;
    StepPrediction& out = step.prediction;
    out.ids = p.ids;
    out.history = p.history;
    out.future = p.future;
    out.z_dim = p.z_dim;
    out.z = p.z;
    step.has_prediction = true;
    auto world = [&](const Polyline& line) {
      Polyline w;
      for (const Vec2& q : line) w.push_back(ego_to_world(frame.ego, q));
      return w;
    };
    const Polyline ego_path = out.future.empty() ? Polyline{} : world(out.future[0]);
    for (std::size_t n = 1; n < out.ids.size(); ++n)
      for (const AgentState& a : frame.agents)
        if (a.id == out.ids[n]) {
          boxes.push_back(geometry::hazard_box(a, f.eps_length, f.eps_width, f.margin_speed));
          paths.push_back(world(out.future[n]));
          step.hazard_ids.push_back(a.id);
          break;
        }
    step.hazard = geometry::hazard(ego_box, ego_path, boxes, paths);
    return;
  }
  for (const AgentState& a : frame.agents) {
    boxes.push_back(geometry::hazard_box(a, f.eps_length, f.eps_width, f.margin_speed));
    step.hazard_ids.push_back(a.id);
  }
  step.hazard = geometry::hazard(ego_box, {}, boxes, {});
}

}  // namespace

RecordedEpisode record_episode(algos::Wcsac& agent, envs::NavigationEnv& env, const Config& config,
                               std::uint64_t seed, int last_frame) {
  RecordedEpisode e;
  e.seed = seed;
  envs::Observation obs = env.reset(seed);
  algos::ActingState acting(/*record_prediction=*/true);
  e.route = env.route();
  e.lanes = env.lane_shapes();
  RecordedStep first;
  first.frame = obs.frame;
  first.speed = obs.path_features[0];
  first.route_progress = obs.route_progress;
  e.steps.push_back(std::move(first));
  while (true) {
    RecordedStep& current = e.steps.back();
    const algos::ActResult act =
        agent.act(acting, obs.frame, obs.path_features, algos::ActMode::kDeterministic);
    capture(act, config, current);
    if (!current.reason.empty()) {
      e.complete = true;
      break;
    }
    if (last_frame >= 0 && current.index >= last_frame) break;
    envs::StepResult r;
    RecordedStep next;
    next.index = current.index + 1;
    try {
      r = env.step(act.action);
    } catch (const SimulationError& err) {
      current.reason = std::string("sim_error: ") + err.what();
      e.complete = true;
      break;
    }
    e.route_length = r.info.route_length;
    next.frame = r.observation.frame;
    next.speed = r.observation.path_features[0];
    next.route_progress = r.info.route_progress;
    next.reward = r.reward;
    next.cost = r.cost;
    next.episode_return = current.episode_return + r.reward;
    next.episode_cost = current.episode_cost + r.cost;
    if (r.terminated || r.truncated)
      next.reason = r.info.reason == EndReason::none ? "ended" : config::name_of(r.info.reason);
    obs = r.observation;
    e.steps.push_back(std::move(next));
  }
  return e;
}

}  // namespace gin::drawing
