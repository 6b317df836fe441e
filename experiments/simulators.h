#pragma once
/// The simulator options every command that runs episodes uses.
#include <string>

#include "envs/navigation_env.h"

namespace gin::experiments {

/// SUMO's messages and the simulator starts and losses appended to `log_file` (RUN/sumo.log;
/// empty: none), `gui` for --gui, and the notes about remote simulators (env.workers_at: one
/// that cannot be reached and is retried, and when it is reached again) logged as warnings.
envs::SimulatorOptions simulator_options(const std::string& log_file, bool gui = false);

}  // namespace gin::experiments
