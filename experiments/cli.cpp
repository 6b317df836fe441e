#include "experiments/cli.h"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <csignal>
#include <limits>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>

#include "experiments/commands/commands.h"
#include "experiments/commands/rollout.h"
#include "experiments/episode_runner.h"
#include "gin/config.h"
#include "gin/error.h"
#include "gin/process.h"

namespace gin::experiments {
namespace {

spdlog::level::level_enum spdlog_level(LogLevel level) {
  switch (level) {
    case LogLevel::trace: return spdlog::level::trace;
    case LogLevel::debug: return spdlog::level::debug;
    case LogLevel::info: return spdlog::level::info;
    case LogLevel::warn: return spdlog::level::warn;
    case LogLevel::error: return spdlog::level::err;
  }
  return spdlog::level::info;
}

}  // namespace

void setup_logging(LogLevel level, const std::string& log_file) {
  std::vector<spdlog::sink_ptr> sinks;
  sinks.push_back(std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
  if (!log_file.empty())
    sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(log_file, false));
  auto logger = std::make_shared<spdlog::logger>("gin", sinks.begin(), sinks.end());
  logger->set_level(spdlog_level(level));
  logger->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%^%l%$] %v");
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
}

void add_config_args(CLI::App& command, ConfigArgs& args) {
  command.add_option("CONFIG", args.path, "experiment YAML file (see experiments/configs/)")
      ->required();
  command.add_option("--set", args.overrides, "override a key: --set section.key=value")
      ->allow_extra_args(false);
}

void add_run_or_checkpoint_arg(CLI::App& command, std::string& path, const std::string& run) {
  command.add_option("RUN_OR_CHECKPOINT", path,
                     run + " (best, else latest checkpoint) or a checkpoint folder")
      ->required();
}

void add_simulation_args(CLI::App& command, SimulationArgs& args, bool with_gui) {
  command
      .add_option("--workers", args.workers,
                  "simulators run at once, one process each (default: the number of cores; "
                  "results do not depend on it)")
      ->check(CLI::Range(1, 256));
  if (with_gui)
    command.add_flag("--gui", args.gui,
                     "show the simulation in sumo-gui (needs a display; one worker)");
}

int resolve_workers(const SimulationArgs& args) {
  if (args.gui) {
    const char* display = std::getenv("DISPLAY");
    if (display == nullptr || *display == '\0')
      throw UsageError(
          "--gui needs a display, and $DISPLAY is not set: run it in a desktop "
          "session (or under xvfb-run), or leave --gui out");
    if (args.workers > 1)
      throw UsageError(
          "--gui shows one simulation: use --workers 1 (or leave --workers out), got " +
          std::to_string(args.workers));
    return 1;
  }
  return args.workers > 0 ? args.workers : default_workers();
}

namespace {

/// `gin config CONFIG [--set k=v]... [--out FILE]`: validate and print the resolved config.
void add_config_command(CLI::App& app) {
  auto args = std::make_shared<ConfigArgs>();
  auto out = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("config", "validate a configuration and print it resolved");
  add_config_args(*cmd, *args);
  cmd->add_option("--out", *out, "write the resolved YAML to this file instead of stdout");
  cmd->callback([args, out]() {
    const Config config = load_config(args->path, args->overrides);
    const std::string text = to_yaml(config);
    if (out->empty()) {
      std::cout << text;
      return;
    }
    std::ofstream file(*out);
    if (!(file << text)) throw Error(*out + ": cannot write the resolved configuration");
  });
}

}  // namespace

int run_cli(int argc, char** argv) {
  prepare_process();
  // A file-size limit (ulimit -f) or a full disk must surface as a write error, not kill us.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"gin: train, evaluate and deploy GIN driving policies in SUMO", "gin"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "gin-cpp 0.1.0");

  add_config_command(app);
  add_train_command(app);
  add_eval_command(app);
  add_export_command(app);
  add_rollout_command(app);
  add_collect_command(app);
  add_sweep_command(app);
  add_table_command(app);
  add_plot_command(app);
  add_render_command(app);
  add_tsne_command(app);
  add_pretrain_command(app);
  add_predict_eval_command(app);

  try {
    // An unknown first word is named, with the commands there are (CLI11 would only say that
    // a subcommand is required).
    if (argc > 1 && argv[1][0] != '-') {
      const std::string word = argv[1];
      std::string names;
      bool known = false;
      for (const CLI::App* sub : app.get_subcommands({})) {
        known = known || sub->get_name() == word;
        names += (names.empty() ? "" : ", ") + sub->get_name();
      }
      if (!known) throw UsageError("unknown command '" + word + "'; the commands are " + names);
    }
    app.parse(argc, argv);
    return kOk;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "gin: usage error: " << e.what() << " (see gin --help)\n";
    return kUsage;
  } catch (const UsageError& e) {
    std::cerr << "gin: usage error: " << e.what() << "\n";
    return kUsage;
  } catch (const Error& e) {
    std::cerr << "gin: error: " << e.what() << "\n";
    return kError;
  } catch (const std::exception& e) {
    std::cerr << "gin: internal error: " << e.what() << "\n";
    return kError;
  }
}

}  // namespace gin::experiments
