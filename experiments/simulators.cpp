#include "experiments/simulators.h"

#include <spdlog/spdlog.h>

namespace gin::experiments {

envs::SimulatorOptions simulator_options(const std::string& log_file, bool gui) {
  envs::SimulatorOptions simulator;
  simulator.log_file = log_file;
  simulator.gui = gui;
  simulator.notice = [](const std::string& line) { spdlog::warn("{}", line); };
  return simulator;
}

}  // namespace gin::experiments
