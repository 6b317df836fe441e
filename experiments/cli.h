#pragma once
/// The `gin` command line: subcommands of DESIGN.md, each registered in cli.cpp.
#include <string>
#include <vector>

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
void setup_logging(const std::string& level, const std::string& log_file = "");

/// Options shared by commands that read an experiment configuration.
struct ConfigArgs {
  std::string path;                    ///< the YAML file
  std::vector<std::string> overrides;  ///< --set section.key=value
};

/// Adds CONFIG and --set to a subcommand.
void add_config_args(CLI::App& command, ConfigArgs& args);

}  // namespace gin::experiments
