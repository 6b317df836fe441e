#include "envs/sumo/sumo_session.h"

#include <libsumo/libsumo.h>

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

/// ms of sumo-gui delay per step: one simulated second per second (the --step-length given).
std::string real_time_delay_ms(const std::vector<std::string>& options) {
  for (std::size_t i = 0; i + 1 < options.size(); ++i)
    if (options[i] == "--step-length") return std::to_string(std::stod(options[i + 1]) * 1000.0);
  return "100";
}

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
    throw SimulationError("a SUMO simulation is already live in this process (held by " +
                          s.owner + "); libsumo runs one simulation per process: destroy it "
                          "first or use another process for '" + owner_ + "'");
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

void SumoSession::start(const std::vector<std::string>& options, bool headless) {
  const bool gui = gui_wanted() && !headless;
  static bool gui_started = false;  // process-wide: libsumo starts the GUI once per process
  if (gui && gui_started)
    throw SimulationError("sumo-gui runs one simulation per process (libsumo cannot reload or "
                          "restart the GUI): start a new simulator process for the next episode");
  if (running_ && !broken_ && !gui) {
    try {
      libsumo::Simulation::load(options);
      return;
    } catch (const std::exception&) {
      close();  // fall through to a fresh start
    }
  } else if (running_) {
    close();
  }
  std::vector<std::string> command;
  command.reserve(options.size() + 3);
  command.push_back(gui ? "sumo-gui" : "sumo");
  command.insert(command.end(), options.begin(), options.end());
  // --start: the GUI runs without waiting for its play button (libsumo's steps drive it);
  // --delay: one simulated second per second, so that a person can follow the episode.
  if (gui) {
    command.insert(command.end(),
                   {"--start", "--quit-on-end", "--delay", real_time_delay_ms(options)});
    gui_started = true;
  }
  try {
    libsumo::Simulation::start(command);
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
    libsumo::Simulation::close();
  } catch (...) {
    // A broken simulation may fail to close; the next start() begins from scratch anyway.
  }
  running_ = false;
  broken_ = false;
}

}  // namespace gin::envs
