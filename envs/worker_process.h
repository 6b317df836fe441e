#pragma once
/// The learner's side of one simulator worker process (gin-env-worker): starting it (or
/// connecting to a remote one), one request/reply exchange at a time with a timeout, its
/// output, and what happened when it died.
/// An exchange is send() then receive() (or call(), both at once): between the two the worker
/// computes while the learner does other work, e.g. sends to the workers of other environments
/// (envs/env_pool.h steps several at once this way).
///
/// The worker is started by fork + exec (never fork alone: the learner runs OpenMP and torch
/// threads, and only exec gives the child a clean process). It talks over two pipes, requests
/// on its fd 3 and replies on its fd 4 (envs/worker_protocol.h); its stdout and stderr (SUMO's
/// messages, an assertion's text) go into a third pipe that this class drains while it waits
/// for a reply: the last kTailLines lines stay in memory for error messages, and everything is
/// appended to `log_file` when one is named. The child gets PR_SET_PDEATHSIG(SIGKILL) (it
/// dies with the thread that started it, so start workers from a thread that lives as long as
/// they do) and exits at EOF on its request pipe; it ignores SIGINT and SIGTERM, so a Ctrl-C
/// or a signal to the process group reaches the learner, which then decides.
///
/// Any failure of an exchange (EOF, EPIPE, a malformed reply, no reply within the timeout)
/// kills the worker (SIGKILL), reaps it and throws gin::SimulationError saying what happened:
/// "signal 11 (Segmentation fault)", "exit status 3", "no reply within 2 s", with the last
/// lines of its output. The object is dead afterwards (alive() false); start a new one.
/// SIGPIPE is ignored in this process from the first start on (a write to a dead worker must
/// fail with EPIPE, not kill the learner). Not thread-safe; several objects may run at once.
///
/// Remote (WorkerLaunch::address set): the worker is a session of `gin-env-worker --listen` on
/// another machine (or this one), and requests and replies cross one TCP connection (Nagle off)
/// with the same messages and checks as the pipes. The constructor connects (at most the
/// launch's timeout); an exchange's failure closes the connection and throws SimulationError
/// naming the address ("simulator at 10.0.0.2:7000 lost during step 57: the worker closed the
/// connection"); the worker's output stays on its machine. pid() is -1.
#include <sys/types.h>

#include <chrono>
#include <deque>
#include <string>

#include "envs/worker_protocol.h"

namespace gin::envs {

struct WorkerLaunch {
  std::string program;      ///< path of gin-env-worker
  std::string log_file;     ///< the worker's output is appended here; empty: memory only
  double timeout_s = 30.0;  ///< s an exchange may take before the worker counts as hung
  /// false: GIN_FAULT_KILL_AT and GIN_FAULT_SIGNAL_AT are removed from the worker's
  /// environment (restarted workers; gin/fault.h)
  bool pass_fault_variables = true;
  bool gui = false;  ///< the worker runs sumo-gui instead of sumo (its --gui flag)
  /// "HOST:PORT" of a `gin-env-worker --listen`: connect to it instead of starting `program`
  std::string address;
};

/// Appends one line to `file` (nothing when it is empty or cannot be opened): the learner's
/// notes about its simulators in RUN/sumo.log.
void append_log_line(const std::string& file, const std::string& line);

class WorkerProcess {
 public:
  /// Lines of the worker's output kept for error messages.
  static constexpr std::size_t kTailLines = 20;

  /// Starts the worker, or connects to the remote one. Throws gin::SimulationError when the
  /// pipes or the process cannot be made (a program that cannot be executed shows up at the
  /// first exchange: exit status 127), or the remote worker cannot be reached ("cannot connect
  /// to the simulator at HOST:PORT: Connection refused").
  explicit WorkerProcess(WorkerLaunch launch);
  /// Kills and reaps a live worker (it holds nothing worth a graceful exit).
  ~WorkerProcess();
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;

  /// Sends one complete message (protocol::encode) and returns the reply. `what` names the
  /// exchange in errors ("step 57", "reset"). `timeout_s` < 0: the launch's timeout.
  protocol::Message call(const std::string& request, const std::string& what,
                         double timeout_s = -1.0);
  /// The first half of call(): writes the request; the timeout counts from here. Throws
  /// gin::Error when a reply is still awaited (one exchange at a time), SimulationError as
  /// call() does.
  void send(const std::string& request, const std::string& what, double timeout_s = -1.0);
  /// The second half: waits for the reply to the request sent (until its deadline). Throws
  /// gin::Error when nothing was sent, SimulationError as call() does.
  protocol::Message receive();
  /// True between send() and receive().
  bool awaiting_reply() const { return awaiting_; }

  bool alive() const { return open_; }
  /// The local worker's process id; -1 for a remote one.
  pid_t pid() const { return pid_; }
  /// "HOST:PORT" of a remote worker; empty for a local one.
  const std::string& address() const { return launch_.address; }
  /// The last lines of the worker's output, joined with " | " (empty when there was none).
  std::string last_output() const;

 private:
  void connect_remote();
  [[noreturn]] void fail(const std::string& cause, const std::string& what, bool by_itself);
  [[noreturn]] void fail_remote(const std::string& cause, const std::string& what);
  void drain_log(int wait_ms);
  void close_fds();
  void open_log_file(const std::string& first_line);
  void write_log_line(const std::string& text);  ///< "[gin] text" into the log file
  std::string describe_status(int status) const;
  /// Waits until `fd` is ready for `events` or the deadline passes, draining the output.
  bool wait_ready(int fd, short events);
  std::string no_reply_cause() const;
  /// "its request pipe", "its reply pipe"; "the connection" for a remote worker.
  const char* channel_name(bool request) const;

  WorkerLaunch launch_;
  pid_t pid_ = -1;
  bool open_ = false;  ///< the process runs (local) or the connection is up (remote)
  int request_fd_ = -1;
  int reply_fd_ = -1;
  int log_fd_ = -1;
  int log_file_fd_ = -1;
  std::string reply_buffer_;
  bool awaiting_ = false;
  std::string pending_what_;  ///< the exchange in flight, for errors
  double pending_timeout_s_ = 0.0;
  std::chrono::steady_clock::time_point deadline_;
  std::string partial_line_;
  std::deque<std::string> tail_;
};

}  // namespace gin::envs
