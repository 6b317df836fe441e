#pragma once
/// The process-wide SUMO simulation (libsumo runs one simulation per process and is not
/// thread-safe) behind one RAII guard.
#include <string>
#include <vector>

namespace gin::envs {

/// Owns the process's libsumo simulation. Only one SumoSession may be alive per process:
/// constructing a second one throws gin::SimulationError naming the holder. Destroying it
/// closes the simulation, after which a new session may be created.
class SumoSession {
 public:
  /// `owner` names the holder in the error a second session gets.
  explicit SumoSession(std::string owner);
  ~SumoSession();
  SumoSession(const SumoSession&) = delete;
  SumoSession& operator=(const SumoSession&) = delete;

  /// Starts the simulation with sumo's command line options (without the program name), or
  /// reloads it with them when one is running. A failed reload is retried once with a fresh
  /// start. Throws gin::SimulationError with SUMO's message on failure.
  void start(const std::vector<std::string>& options);
  /// Closes the simulation (no-op when none is running). Never throws.
  void close() noexcept;
  /// True after a successful start() until close() or a failure.
  bool running() const { return running_; }
  /// Marks the simulation as unusable (after a SUMO error): the next start() does a fresh start.
  void mark_broken() { broken_ = true; }

  /// Sets SUMO_HOME to /usr/share/sumo when it is unset (SUMO's tools and some data need it).
  static void ensure_sumo_home();
  /// Process-wide: later start()s run sumo-gui (started at once, closed at the end) instead
  /// of sumo. Set by gin-env-worker --gui before the first session.
  static void use_gui(bool on);

 private:
  std::string owner_;
  bool running_ = false;
  bool broken_ = false;
};

}  // namespace gin::envs
