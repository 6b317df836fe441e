#pragma once
/// Starting this executable again as a child process (libsumo allows one simulation per
/// process): `gin sweep` runs one `gin train` per seed, `gin train --restarts N` runs the
/// training in a child that it restarts after a crash. Also running other programs (sbatch).
#include <sys/types.h>

#include <string>
#include <vector>

namespace gin::experiments {

struct ChildOptions {
  std::string log_path;            ///< stdout and stderr appended to this file (empty: inherited)
  bool own_process_group = false;  ///< terminal signals (Ctrl-C) then reach only the parent
  std::vector<std::string> environment;  ///< extra NAME=VALUE entries on top of ours
};

/// Starts /proc/self/exe with argv (argv[0] included). Throws gin::Error when it cannot.
pid_t spawn_self(const std::vector<std::string>& argv, const ChildOptions& options = {});

/// How a child ended: its exit code, or the signal that killed it (exit_code -1 then).
struct ChildExit {
  int exit_code = -1;
  int signal = 0;
  /// The conventional shell status: exit_code, or 128 + signal.
  int status() const { return signal != 0 ? 128 + signal : exit_code; }
  std::string describe() const;  ///< "exit code 2" or "signal 6 (Aborted)"
};

/// Waits for that child (retrying on EINTR).
ChildExit wait_child(pid_t pid);

/// Starts the child like spawn_self and waits for it, passing SIGINT and SIGTERM that reach
/// this process on to it meanwhile (the previous handlers are restored after). Sets
/// `*stop_forwarded` when one was passed on.
ChildExit run_child(const std::vector<std::string>& argv, const ChildOptions& options,
                    bool* stop_forwarded = nullptr);

/// The full path of `program` found on $PATH (a name with a '/' is taken as it is); empty
/// when there is no executable file of that name.
std::string find_on_path(const std::string& program);

/// What an external program printed and how it ended.
struct ProgramOutput {
  ChildExit exit;
  std::string out;  ///< its stdout
  std::string err;  ///< its stderr
};

/// Runs an external program (argv[0] looked up on $PATH) to its end and collects stdout and
/// stderr separately. Throws gin::Error when it cannot be started.
ProgramOutput run_program(const std::vector<std::string>& argv);

}  // namespace gin::experiments
