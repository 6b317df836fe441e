#pragma once
/// The SUMO navigation environment (Safety-Gymnasium style API): what the trainer, evaluation,
/// collect, rollout, render and gin-drive use.
///
/// One episode: a route of env.route_length_min..max metres between a random start and goal on
/// the network (SUMO's router, A*), the global path along the lane centre lines (junction
/// internal lanes included), an ego driven by a kinematic bicycle model and placed in SUMO with
/// moveToXY(keepRoute=2) every step, and NPCs driven by SUMO's models around it that react to
/// the ego. Every reset reloads SUMO with a seed derived from the root seed and the episode
/// seed, so the same (root_seed, seed) gives a bit-identical episode.
///
/// Traffic: env.npc_count NPCs (SUMO's Krauss car-following and LC2013 lane changing) are placed
/// on lanes within env.npc_route_distance of the route, at least env.npc_start_clearance from the
/// ego at reset. How they drive is env.traffic (gin/options/env.h, TrafficKind):
///  * paper (the default, the paper's CARLA traffic manager): every NPC ignores right of way and
///    lights (SUMO speed mode 7: it keeps a safe speed behind its leader and still waits for a
///    foe already inside a junction), does not dawdle (sigma 0), drives at a speed factor drawn
///    uniformly from [env.npc_speed_factor_min, _max] with time headway env.npc_headway, and
///    brakes to stop short of the ego whenever its path ahead meets the ego's predicted box
///    within 3 s (a standing ego too, in junctions too: SUMO's drivers see the ego only as a
///    leader in their lane). NPCs ahead of the ego within the sensor range are not removed for
///    standing still, and NPCs near it get a new destination before they would arrive, so none
///    vanishes in front of it;
///  * yielding: SUMO's drivers with right of way, dawdling (sigma 0.5) and speed factors
///    N(1, env.speed_factor_dev); a share env.ignore_rules_probability ignores right of way and
///    red lights. Queues form at the junction entries.
/// Every step the environment removes and replaces NPCs that are farther than env.npc_radius
/// from the ego, that SUMO could not insert within 3 s, that collided with another NPC, that
/// SUMO teleports (blocked 10 s), or that moved less than 1 m in 10 s (gridlock; with paper
/// traffic not those ahead of the ego); replacements enter at least env.npc_min_spawn_distance
/// from the ego. NPCs that reach their destination are replaced too. Ids are never reused
/// within an episode. SUMO's followers assume the ego brakes at up to env.max_brake.
///
/// The observation's path features are F_k and the leader block of the route leader: the
/// nearest vehicle in the ego's corridor ahead along the route, as the rule driver's gap keeping
/// finds it (envs/route_corridor.h, gin/features/path_tracking.h).
///
/// Probes (env.probe, envs/probes.h): a staged scene per episode on the probe map instead of a
/// random route and traffic.
///
/// Collisions: the project's oriented-box test (gin/geometry/box.h) of the ego against every
/// NPC decides; SUMO's collision list (action "warn") is only a backstop. Cost =
/// clip(env.collision_cost_per_speed * |v_ego - v_npc|, env.collision_cost_min, ..._max).
///
/// Coordinates: world frame in metres, yaw counter-clockwise from +x (SUMO's compass angles are
/// converted here), vehicle positions are box centres (SUMO's are front bumpers).
///
/// The simulator runs in a process of its own: each NavigationEnv starts one gin-env-worker
/// (envs/worker/gin_env_worker.cpp, which owns libsumo and runs envs/sumo/InProcessEnv) and
/// exchanges one small message per call with it (envs/worker_protocol.h). A crash of SUMO
/// (an assertion abort, a segmentation fault, SIGKILL, a hang past env.sim_timeout_s) ends
/// that process only: the call in progress throws gin::SimulationError naming the cause and
/// SUMO's last output, the episode is over, and the next reset() starts a new worker. Several
/// NavigationEnv objects may be alive at once (one worker each). Episodes are bit-identical to
/// the in-process simulation (doubles cross the pipe as their bytes). Not thread-safe.
///
/// With env.workers_at the simulator is a session of a `gin-env-worker --listen` process
/// (possibly on another machine) reached over TCP, with the same messages: the environment
/// connects instead of starting a process, a lost connection is a lost simulator (the step
/// throws SimulationError naming the address, the next reset() reconnects), and a worker that
/// cannot be reached is retried with backoff for env.workers_reconnect_s before the reset or
/// the constructor throws.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "envs/env.h"

namespace gin::envs {

class WorkerProcess;
struct WorkerLaunch;

/// Where the simulator process's output goes, and which program it is.
struct SimulatorOptions {
  /// SUMO's messages (the worker's stdout and stderr) and one line per worker start and loss
  /// are appended to this file (e.g. RUN/sumo.log); empty: only the last lines are kept, for
  /// the errors.
  std::string log_file;
  /// The worker program; empty: $GIN_ENV_WORKER, else gin-env-worker next to this
  /// executable, else the one of the build tree (with `gui`: $GIN_ENV_WORKER_TRACI, else
  /// gin-env-worker-traci, found the same way).
  std::string worker_program;
  /// Show the simulation in SUMO's window: the simulator is gin-env-worker-traci, whose
  /// sumo-gui (--start --quit-on-end --delay 1000: real time) is a process of
  /// its own that the environment's steps drive over TraCI, so a --gui episode is the headless
  /// one; needs a display. Steps then wait for the window (no env.sim_timeout_s).
  bool gui = false;
  /// Which environment of a pool this is: with env.workers_at it connects to address
  /// env_index mod n.
  int env_index = 0;
  /// Called with one line when a remote simulator cannot be reached and is retried, and when
  /// it is reached again (the runner logs it); the lines also go to `log_file`.
  std::function<void(const std::string&)> notice;
};

/// The Env API (envs/env.h) over the simulator process. Beyond it: reset() and step() also
/// throw gin::SimulationError when the simulator process is lost (a reset replaces a lost
/// process and tries once more first; after a step the episode is then over: reset() next);
/// npc_states() asks the simulator (empty when none runs); inject_fault() arms the running
/// simulator, or the next one started, and is lost with it if it dies first.
class NavigationEnv final : public Env {
 public:
  /// Starts the simulator process, which loads the network (env.net_file, or
  /// default_net_file() when empty) and checks options. Throws gin::DataError when the network
  /// cannot be loaded, gin::SimulationError when the simulator cannot be started.
  /// With `start` kDeferred the constructor returns once the simulator process is launched and
  /// its start-up request sent, and finish_start() waits for it: several environments then
  /// start at the same time (EnvPool). Call finish_start() before anything else.
  enum class Start { kWait, kDeferred };
  explicit NavigationEnv(const EnvOptions& options, std::uint64_t root_seed,
                         SimulatorOptions simulator = {}, Start start = Start::kWait);
  /// The second half of a deferred start (a no-op otherwise); throws as the constructor does.
  void finish_start();
  ~NavigationEnv() override;

  Observation reset(std::uint64_t seed) override;
  Observation reset(std::uint64_t seed, const ScenarioSpec& scenario) override;
  StepResult step(const std::array<double, 2>& action) override;

  /// reset() and step() in two halves, so that several environments compute at once (send to
  /// each, then receive from each; envs/env_pool.h). Between a send and its receive only the
  /// matching receive may be called. The receives throw what reset() and step() throw; a
  /// send throws gin::SimulationError when the simulator is lost already (step) or cannot be
  /// started (reset), the episode is then over as with step().
  void send_reset(std::uint64_t seed, const ScenarioSpec* scenario = nullptr);
  Observation receive_reset();
  void send_step(const std::array<double, 2>& action);
  StepResult receive_step();

  int live_npc_count() const override { return live_npcs_; }
  std::vector<AgentState> npc_states() const override;

  /// The simulator process's pid, -1 while none runs or it is remote (tests, diagnostics).
  int simulator_pid() const;
  /// "HOST:PORT" of the remote simulator (env.workers_at); empty for a local one.
  const std::string& simulator_address() const { return address_; }
  /// Simulator processes started so far (1 after construction; +1 per replacement).
  int simulator_starts() const { return starts_; }

 private:
  void arm_fault(int at_step, FaultKind kind) override;
  void start_simulator();
  /// Connects to address_, retrying with backoff for env.workers_reconnect_s.
  std::unique_ptr<WorkerProcess> connect_remote(const WorkerLaunch& launch);
  void notify(const std::string& line) const;
  void send_start();           ///< launches the simulator process and sends its start-up request
  void receive_start();        ///< waits for its ready reply (the road network on the first start)
  std::string pending_reset_;  ///< the encoded reset request in flight (sent again on a loss)

  std::unique_ptr<WorkerProcess> worker_;
  std::unique_ptr<WorkerProcess> starting_;  ///< between send_start() and receive_start()
  SimulatorOptions simulator_;
  std::string worker_program_;
  std::string address_;  ///< the remote simulator's; empty: a local process
  bool unreachable_ = false;  ///< the last connect_remote() gave up (a reset does not retry it)
  int starts_ = 0;
  int live_npcs_ = 0;
  int pending_fault_step_ = -1;
  FaultKind pending_fault_kind_ = FaultKind::kSumoError;
};

}  // namespace gin::envs
