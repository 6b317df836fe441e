#include "envs/sumo/sumo_session.h"

#include "envs/sumo/sumo_api.h"

#include <cstdlib>
#include <mutex>

#include "gin/error.h"

namespace gin::envs {
namespace {

constexpr const char* kDefaultSumoHome = "/usr/share/sumo";

/// The one slot of the process (function-local static: initialised on first use, thread-safe).
struct SessionSlot {
  std::mutex mutex;
  bool taken = false;
  std::string owner;
};

SessionSlot& slot() {
  static SessionSlot instance;
  return instance;
}

/// sumo-gui's --delay, in ms per simulated second in SUMO 1.15 (measured: with --step-length
/// 0.1, --delay 100 gave 10 ms a step and 1000 gave 100 ms): 1000 is real time at any dt.
constexpr const char* kRealTimeDelayMs = "1000";

bool& gui_wanted() {
  static bool gui = false;
  return gui;
}

}  // namespace

void SumoSession::use_gui(bool on) { gui_wanted() = on; }

void SumoSession::ensure_sumo_home() {
  if (std::getenv("SUMO_HOME") == nullptr) setenv("SUMO_HOME", kDefaultSumoHome, 0);
}

SumoSession::SumoSession(std::string owner) : owner_(std::move(owner)) {
  SessionSlot& s = slot();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.taken)
    throw SimulationError("a SUMO simulation is already live in this process (held by " + s.owner +
                          "); libsumo runs one simulation per process: destroy it "
                          "first or use another process for '" +
                          owner_ + "'");
  s.taken = true;
  s.owner = owner_;
  ensure_sumo_home();
}

SumoSession::~SumoSession() {
  close();
  SessionSlot& s = slot();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.taken = false;
  s.owner.clear();
}

void SumoSession::start(const std::vector<std::string>& options) {
  const bool gui = gui_wanted();
  if (gui && !kSumoOverTraci)
    throw SimulationError(
        "sumo-gui runs only from gin-env-worker-traci: libsumo's built-in GUI "
        "cannot be reloaded and steps the simulation on a thread of its own");
  // --start: the GUI runs without waiting for its play button (the environment's steps drive
  // it over TraCI; a reload without it waits for the button, and the next step for ever);
  // --delay: one simulated second per second, so that a person can follow it.
  std::vector<std::string> arguments = options;
  if (gui)
    arguments.insert(arguments.end(), {"--start", "--quit-on-end", "--delay", kRealTimeDelayMs});
  if (running_ && !broken_) {
    try {
      sumo::Simulation::load(arguments);
      return;
    } catch (const std::exception&) {
      close();  // fall through to a fresh start
    }
  } else if (running_) {
    close();
  }
  std::vector<std::string> command;
  command.reserve(arguments.size() + 1);
  command.push_back(gui ? "sumo-gui" : "sumo");
  command.insert(command.end(), arguments.begin(), arguments.end());
  try {
    sumo::Simulation::start(command);
  } catch (const std::exception& e) {
    running_ = false;
    throw SimulationError(std::string("SUMO failed to start: ") + e.what());
  }
  running_ = true;
  broken_ = false;
}

void SumoSession::close() noexcept {
  if (!running_) return;
  try {
    sumo::Simulation::close();
  } catch (...) {
    // A broken simulation may fail to close; the next start() begins from scratch anyway.
  }
  running_ = false;
  broken_ = false;
}

}  // namespace gin::envs
