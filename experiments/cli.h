#pragma once
/// The `gin` command line: one subcommand per file in commands/, each registered in cli.cpp.
#include <string>
#include <vector>

#include "gin/options/run.h"

namespace CLI {
class App;
}

namespace gin::experiments {

/// Exit codes of the `gin` executable.
enum ExitCode : int { kOk = 0, kError = 2, kUsage = 64 };

/// Parses argv, runs the command, and turns every error into a one-line message on stderr and
/// an exit code (gin::Error -> 2, usage errors -> 64). Never throws.
int run_cli(int argc, char** argv);

/// Sets up spdlog for the executable: a console sink on stderr and, when `log_file` is not empty,
/// a file sink. Library code never configures logging.
void setup_logging(LogLevel level, const std::string& log_file = "");

/// Options shared by commands that read an experiment configuration.
struct ConfigArgs {
  std::string path;                    ///< the YAML file
  std::vector<std::string> overrides;  ///< --set section.key=value
};

/// Adds CONFIG and --set to a subcommand.
void add_config_args(CLI::App& command, ConfigArgs& args);

/// Adds the required RUN_OR_CHECKPOINT (RunDirectory::from_run_or_checkpoint resolves it) to a
/// subcommand that reads a trained policy; `run` names the runs it takes.
void add_run_or_checkpoint_arg(CLI::App& command, std::string& path,
                               const std::string& run = "run directory");

/// Options of commands that run simulations: how many at once, and whether to show them.
struct SimulationArgs {
  int workers = 0;   ///< --workers K; 0: the cores this process may use (1 with --gui)
  bool gui = false;  ///< --gui: SUMO's own window (sumo-gui)
};

/// Adds --workers and, when `with_gui`, --gui to a subcommand.
void add_simulation_args(CLI::App& command, SimulationArgs& args, bool with_gui);

/// The number of simulators to run: --workers, else the cores this process may use, else 1
/// with --gui. Throws UsageError, before anything is started, when --gui is asked for without
/// a display ($DISPLAY unset) or with more than one worker.
int resolve_workers(const SimulationArgs& args);

}  // namespace gin::experiments
