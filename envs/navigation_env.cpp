// NavigationEnv: the learner's side of the simulator worker (see the header). It keeps what the
// callers read between calls (the route, the last observation, the network) so that only
// reset, step, npc_states and inject_fault cross to the worker.
#include "envs/navigation_env.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "envs/worker_process.h"
#include "envs/worker_protocol.h"
#include "gin/error.h"
#include "gin/io/host_port.h"

#ifndef GIN_ENV_WORKER_PATH
#define GIN_ENV_WORKER_PATH ""
#endif
#ifndef GIN_ENV_WORKER_TRACI_PATH
#define GIN_ENV_WORKER_TRACI_PATH ""
#endif

namespace gin::envs {
namespace {

namespace fs = std::filesystem;

constexpr const char* kWorkerVariable = "GIN_ENV_WORKER";
constexpr const char* kWorkerName = "gin-env-worker";
// --gui: the worker built on libtraci, whose sumo-gui is a process of its own (envs/sumo/sumo_api.h).
constexpr const char* kTraciWorkerVariable = "GIN_ENV_WORKER_TRACI";
constexpr const char* kTraciWorkerName = "gin-env-worker-traci";
// Start-up (exec, loading the libraries, SUMO's start, reading the network) may take a few
// seconds on a loaded machine; a short env.sim_timeout_s (tests of hangs) must not cut it.
constexpr double kMinStartupTimeoutSeconds = 30.0;
constexpr int kResetTries = 2;
// With sumo-gui a user may pause the simulation in its window for as long as they like.
constexpr double kGuiTimeoutSeconds =
    7 * 24 * 3600.0;  // a reset whose simulator is lost is tried once more
// A remote simulator that cannot be reached is tried again after these waits (doubling).
constexpr double kFirstRetrySeconds = 0.25;
constexpr double kLongestRetrySeconds = 5.0;

std::string format_seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", s);
  return buf;
}

/// The address environment `index` of a pool uses, "" when env.workers_at is empty.
std::string remote_address(const EnvOptions& options, int index) {
  std::vector<io::HostPort> addresses;
  try {
    addresses = io::parse_host_port_list(options.workers_at);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("env.workers_at: ") + e.what());
  }
  if (addresses.empty()) return "";
  const auto n = static_cast<int>(addresses.size());
  return addresses[static_cast<std::size_t>(((index % n) + n) % n)].text();
}

bool executable(const std::string& path) {
  return !path.empty() && ::access(path.c_str(), X_OK) == 0 && fs::is_regular_file(path);
}

/// The worker program: `configured`, else $GIN_ENV_WORKER, else `name` beside this program,
/// else the build tree's (`built`).
std::string find_worker_program(const std::string& configured, const char* variable,
                                const char* name, const char* built) {
  if (!configured.empty()) return configured;
  if (const char* v = std::getenv(variable); v && *v) return v;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const std::string beside = ec ? std::string() : (self.parent_path() / name).string();
  if (executable(beside)) return beside;
  if (executable(built)) return built;
  throw SimulationError(std::string("cannot find the simulator program ") + name +
                        " (looked beside " + (beside.empty() ? "this program" : beside) +
                        " and at '" + built + "'): build it (cmake --build) or set " + variable);
}

/// Rethrows a worker's Error reply as the class it was thrown as there.
[[noreturn]] void rethrow(const protocol::ErrorReply& e) {
  using Kind = protocol::ErrorReply::Kind;
  switch (e.kind) {
    case Kind::kSimulation:
      throw SimulationError(e.message);
    case Kind::kData:
      throw DataError(e.message);
    case Kind::kConfig:
      throw ConfigError(e.message);
    case Kind::kError:
      break;
  }
  throw Error(e.message);
}

/// The reply as a T, or the worker's error rethrown.
template <class T>
T expect(const protocol::Message& m) {
  if (m.type == protocol::MessageType::kError) rethrow(protocol::decode<protocol::ErrorReply>(m));
  return protocol::decode<T>(m);
}

}  // namespace

NavigationEnv::NavigationEnv(const EnvOptions& options, std::uint64_t root_seed,
                             SimulatorOptions simulator, Start start)
    : Env(options, root_seed), simulator_(std::move(simulator)) {
  net_file_ = readable_net_file(options_);
  address_ = remote_address(options_, simulator_.env_index);
  if (!address_.empty() && simulator_.gui)
    throw ConfigError(
        "--gui shows a simulator of this machine: it cannot be combined with env.workers_at (" +
        options_.workers_at + ")");
  if (address_.empty())
    worker_program_ = simulator_.gui
                          ? find_worker_program(simulator_.worker_program, kTraciWorkerVariable,
                                                kTraciWorkerName, GIN_ENV_WORKER_TRACI_PATH)
                          : find_worker_program(simulator_.worker_program, kWorkerVariable,
                                                kWorkerName, GIN_ENV_WORKER_PATH);
  send_start();
  if (start == Start::kWait) receive_start();
}

NavigationEnv::~NavigationEnv() = default;

int NavigationEnv::simulator_pid() const {
  return worker_ && worker_->alive() ? worker_->pid() : -1;
}

void NavigationEnv::finish_start() {
  if (starting_) receive_start();
}

void NavigationEnv::start_simulator() {
  send_start();
  receive_start();
}

void NavigationEnv::notify(const std::string& line) const {
  append_log_line(simulator_.log_file, "[gin] " + line);
  if (simulator_.notice) simulator_.notice(line);
}

std::unique_ptr<WorkerProcess> NavigationEnv::connect_remote(const WorkerLaunch& launch) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  double wait_s = kFirstRetrySeconds;
  unreachable_ = false;
  for (int attempt = 1;; ++attempt) {
    try {
      auto worker = std::make_unique<WorkerProcess>(launch);
      if (attempt > 1)
        notify("reached the simulator at " + address_ + " after " + std::to_string(attempt) +
               " attempts");
      return worker;
    } catch (const SimulationError& e) {
      const double waited_s = std::chrono::duration<double>(Clock::now() - start).count();
      const double left_s = options_.workers_reconnect_s - waited_s;
      unreachable_ = left_s <= 0.0;
      if (unreachable_)
        throw SimulationError(std::string(e.what()) + " (" + std::to_string(attempt) +
                              " attempts in " + format_seconds(waited_s) +
                              " s, env.workers_reconnect_s " +
                              format_seconds(options_.workers_reconnect_s) + ")");
      const double next_s = std::min(wait_s, left_s);
      notify(std::string(e.what()) + "; trying again in " + format_seconds(next_s) + " s");
      std::this_thread::sleep_for(std::chrono::duration<double>(next_s));
      wait_s = std::min(2.0 * wait_s, kLongestRetrySeconds);
    }
  }
}

void NavigationEnv::send_start() {
  worker_.reset();
  WorkerLaunch launch;
  launch.program = worker_program_;
  launch.log_file = simulator_.log_file;
  launch.timeout_s = simulator_.gui ? kGuiTimeoutSeconds : options_.sim_timeout_s;
  launch.gui = simulator_.gui;
  launch.address = address_;
  if (address_.empty()) {
    // A test fault (GIN_FAULT_KILL_AT, GIN_FAULT_SIGNAL_AT) fires once per process: only the
    // first simulator this process starts gets the variables, whichever environment starts it.
    static std::atomic<bool> fault_variables_passed{false};
    launch.pass_fault_variables = !fault_variables_passed.exchange(true);
    starting_ = std::make_unique<WorkerProcess>(launch);
  } else {
    starting_ = connect_remote(launch);
  }
  ++starts_;
  protocol::InitRequest init;
  init.options = options_;
  init.root_seed = root_seed_;
  starting_->send(protocol::encode(init), "start-up",
                  std::max(launch.timeout_s, kMinStartupTimeoutSeconds));
}

void NavigationEnv::receive_start() {
  GIN_CHECK(starting_ != nullptr, "NavigationEnv: no simulator start-up in progress");
  std::unique_ptr<WorkerProcess> worker = std::move(starting_);
  auto ready = expect<protocol::ReadyReply>(worker->receive());
  if (!network_) {
    network_ = std::make_unique<RoadNetwork>(
        RoadNetwork::from_parts(std::move(ready.lanes), std::move(ready.edges)));
    lane_shapes_ = network_->lane_shapes();
  }
  worker_ = std::move(worker);
  if (pending_fault_step_ >= 0) arm_fault(pending_fault_step_, pending_fault_kind_);
}

Observation NavigationEnv::reset(std::uint64_t seed) {
  send_reset(seed, nullptr);
  return receive_reset();
}

Observation NavigationEnv::reset(std::uint64_t seed, const ScenarioSpec& scenario) {
  send_reset(seed, &scenario);
  return receive_reset();
}

void NavigationEnv::send_reset(std::uint64_t seed, const ScenarioSpec* scenario) {
  done_ = true;
  protocol::ResetRequest req;
  req.seed = seed;
  req.staged = scenario != nullptr;
  if (scenario) req.scenario = *scenario;
  pending_reset_ = protocol::encode(req);
  for (int attempt = 1;; ++attempt) {
    try {
      if (!worker_ || !worker_->alive()) start_simulator();
      worker_->send(pending_reset_, "reset");
      return;
    } catch (const SimulationError&) {
      // An unreachable remote simulator was retried for env.workers_reconnect_s already.
      if ((worker_ && worker_->alive()) || attempt >= kResetTries || unreachable_) throw;
    }
  }
}

Observation NavigationEnv::receive_reset() {
  GIN_CHECK(!pending_reset_.empty(), "NavigationEnv::receive_reset() without send_reset()");
  const std::string request = std::move(pending_reset_);
  pending_reset_.clear();
  for (int attempt = 1;; ++attempt) {
    try {
      if (attempt > 1) {  // the first simulator was lost: a new one gets the request again
        start_simulator();
        worker_->send(request, "reset");
      }
      const auto reply = expect<protocol::ResetReply>(worker_->receive());
      route_path_ = features::Path(reply.route);
      route_edges_ = reply.route_edges;
      live_npcs_ = reply.live_npcs;
      last_obs_ = reply.observation;
      step_count_ = 0;
      done_ = false;
      return last_obs_;
    } catch (const SimulationError&) {
      // An error the simulator replied (no route, SUMO raising) leaves it running: rethrown.
      // A lost simulator process is replaced once; the same loss twice is rethrown.
      if ((worker_ && worker_->alive()) || attempt >= kResetTries || unreachable_) throw;
    }
  }
}

StepResult NavigationEnv::step(const std::array<double, 2>& action) {
  send_step(action);
  return receive_step();
}

void NavigationEnv::send_step(const std::array<double, 2>& action) {
  GIN_CHECK(!done_,
            "NavigationEnv::step() after the episode ended (or before reset()): "
            "call reset() first");
  GIN_CHECK(worker_ && worker_->alive(), "NavigationEnv::step() without a simulator process");
  protocol::StepRequest req;
  req.action = action;
  try {
    worker_->send(protocol::encode(req), "step " + std::to_string(step_count_ + 1));
  } catch (const Error&) {
    done_ = true;  // whatever failed, this episode cannot go on
    throw;
  }
}

StepResult NavigationEnv::receive_step() {
  GIN_CHECK(worker_ && worker_->alive() && worker_->awaiting_reply(),
            "NavigationEnv::receive_step() without send_step()");
  protocol::StepReply reply;
  try {
    reply = expect<protocol::StepReply>(worker_->receive());
  } catch (const Error&) {
    done_ = true;  // whatever failed, this episode cannot go on
    throw;
  }
  step_count_ = reply.result.info.step;
  live_npcs_ = reply.live_npcs;
  done_ = reply.result.terminated || reply.result.truncated;
  last_obs_ = reply.result.observation;
  return std::move(reply.result);
}

std::vector<AgentState> NavigationEnv::npc_states() const {
  if (!worker_ || !worker_->alive()) return {};
  return expect<protocol::NpcStatesReply>(
             worker_->call(protocol::encode(protocol::NpcStatesRequest{}), "npc_states"))
      .npcs;
}

void NavigationEnv::arm_fault(int at_step, FaultKind kind) {
  if (!worker_ || !worker_->alive()) {
    pending_fault_step_ = at_step;
    pending_fault_kind_ = kind;
    return;
  }
  pending_fault_step_ = -1;
  protocol::InjectFaultRequest req;
  req.at_step = at_step;
  req.kind = kind;
  expect<protocol::AckReply>(worker_->call(protocol::encode(req), "inject_fault"));
}

}  // namespace gin::envs
