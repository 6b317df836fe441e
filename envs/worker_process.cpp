#include "envs/worker_process.h"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "gin/error.h"
#include "gin/fault.h"
#include "gin/io/host_port.h"

extern char** environ;

namespace gin::envs {
namespace {

using Clock = std::chrono::steady_clock;

// The worker's descriptors (envs/worker/gin_env_worker.cpp reads the same numbers).
constexpr int kChildRequestFd = 3;
constexpr int kChildReplyFd = 4;
constexpr int kFirstFreeFd = 5;
constexpr int kHighFd = 10;           // temporary home of the fds while they are rearranged
constexpr int kExitExecFailed = 127;  // as a shell reports a program it cannot run
constexpr int kExitParentGone = 125;
constexpr int kExitGraceMs = 2000;  // a worker that closed its pipes gets this long to end
constexpr int kLogDrainMs = 1000;   // reading its last output after it ended
constexpr std::size_t kReadChunk = 64 * 1024;
constexpr std::size_t kErrorLines = 3;  // output lines quoted in an error
constexpr int kLogFileMode = 0644;

void ignore_sigpipe_once() {
  static std::once_flag once;
  // A write to a dead worker's pipe must fail with EPIPE (handled) instead of killing the
  // learner with SIGPIPE.
  std::call_once(once, [] { ::signal(SIGPIPE, SIG_IGN); });
}

void set_nonblocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK); }

std::string format_seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

/// Runs in the forked child until exec: async-signal-safe calls only (the learner is
/// multi-threaded, and the child has only this thread and copies of every lock).
[[noreturn]] void exec_child(pid_t parent, int request_read, int reply_write, int log_write,
                             int devnull, char* const* argv, char* const* envp) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(kExitParentGone);  // the learner died before prctl
  const int r = ::fcntl(request_read, F_DUPFD, kHighFd);
  const int w = ::fcntl(reply_write, F_DUPFD, kHighFd);
  const int l = ::fcntl(log_write, F_DUPFD, kHighFd);
  const int n = ::fcntl(devnull, F_DUPFD, kHighFd);
  if (r < 0 || w < 0 || l < 0 || n < 0 || ::dup2(n, 0) < 0 || ::dup2(l, 1) < 0 ||
      ::dup2(l, 2) < 0 || ::dup2(r, kChildRequestFd) < 0 || ::dup2(w, kChildReplyFd) < 0)
    ::_exit(kExitExecFailed);
  if (::syscall(SYS_close_range, kFirstFreeFd, ~0U, 0) != 0)
    for (int fd = kFirstFreeFd; fd < 1024; ++fd) ::close(fd);
  struct sigaction action {};
  action.sa_handler = SIG_DFL;
  ::sigaction(SIGPIPE, &action, nullptr);
  action.sa_handler = SIG_IGN;  // the learner decides when its simulator ends
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  sigset_t all;
  sigemptyset(&all);
  ::sigprocmask(SIG_SETMASK, &all, nullptr);
  ::execve(argv[0], argv, envp);
  static const char msg[] = "gin-env-worker: cannot execute the simulator program\n";
  [[maybe_unused]] const ssize_t ignored = ::write(2, msg, sizeof msg - 1);
  ::_exit(kExitExecFailed);
}

Clock::time_point deadline_after(double seconds) {
  return Clock::now() + std::chrono::microseconds(static_cast<long long>(std::ceil(seconds * 1e6)));
}

int milliseconds_until(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return static_cast<int>(std::max<long long>(0, left.count()));
}

/// A connected, non-blocking TCP socket to `a`, or -1 with the reason in `error`.
int connect_before(const addrinfo& a, Clock::time_point deadline, std::string& error) {
  const int fd = ::socket(a.ai_family, a.ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, a.ai_protocol);
  if (fd < 0) {
    error = std::strerror(errno);
    return -1;
  }
  int rc = ::connect(fd, a.ai_addr, a.ai_addrlen);
  if (rc != 0 && errno == EINPROGRESS) {
    pollfd p{fd, POLLOUT, 0};
    int ready = 0;
    do {
      ready = ::poll(&p, 1, milliseconds_until(deadline));
    } while (ready < 0 && errno == EINTR);
    int so_error = ETIMEDOUT;
    socklen_t length = sizeof so_error;
    if (ready > 0) ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &so_error, &length);
    rc = so_error == 0 ? 0 : -1;
    errno = so_error;
  }
  if (rc != 0) {
    error = errno == ETIMEDOUT ? "no answer (connection timed out)" : std::strerror(errno);
    ::close(fd);
    return -1;
  }
  // Requests and replies are small and strictly alternate: Nagle's delay would hold each one.
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return fd;
}

}  // namespace

void append_log_line(const std::string& file, const std::string& line) {
  if (file.empty()) return;
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, kLogFileMode);
  if (fd < 0) return;
  const std::string text = line + "\n";
  [[maybe_unused]] const ssize_t ignored = ::write(fd, text.data(), text.size());
  ::close(fd);
}

WorkerProcess::WorkerProcess(WorkerLaunch launch) : launch_(std::move(launch)) {
  ignore_sigpipe_once();
  if (!launch_.address.empty()) {
    connect_remote();
    return;
  }
  int request[2], reply[2], log[2];
  if (::pipe2(request, O_CLOEXEC) != 0 || ::pipe2(reply, O_CLOEXEC) != 0 ||
      ::pipe2(log, O_CLOEXEC) != 0)
    throw SimulationError(std::string("cannot create the simulator's pipes: ") +
                          std::strerror(errno));
  const int devnull = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  // Everything the child needs is built before fork: it must not allocate.
  const pid_t parent = ::getpid();
  std::vector<std::string> args{launch_.program, "--parent-pid", std::to_string(parent)};
  if (launch_.gui) args.push_back("--gui");
  std::vector<std::string> env;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) {
    const std::string entry(*e);
    if (!launch_.pass_fault_variables &&
        (entry.rfind(std::string(fault::kKillAtVariable) + "=", 0) == 0 ||
         entry.rfind(std::string(fault::kSignalAtVariable) + "=", 0) == 0))
      continue;
    env.push_back(entry);
  }
  std::vector<char*> argv, envp;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);

  const pid_t pid = ::fork();
  if (pid == 0) exec_child(parent, request[0], reply[1], log[1], devnull, argv.data(), envp.data());
  const int fork_errno = errno;
  for (int fd : {request[0], reply[1], log[1], devnull})
    if (fd >= 0) ::close(fd);
  request_fd_ = request[1];
  reply_fd_ = reply[0];
  log_fd_ = log[0];
  if (pid < 0) {
    close_fds();
    throw SimulationError(std::string("cannot start the simulator process: ") +
                          std::strerror(fork_errno));
  }
  pid_ = pid;
  open_ = true;
  for (int fd : {request_fd_, reply_fd_, log_fd_}) set_nonblocking(fd);
  open_log_file("simulator process " + std::to_string(pid_) + " started");
}

void WorkerProcess::connect_remote() {
  const std::string& address = launch_.address;
  io::HostPort target;
  try {
    target = io::parse_host_port(address);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("simulator address: ") + e.what());
  }
  const std::string prefix = "cannot connect to the simulator at " + address + ": ";
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(target.port);
  if (const int rc = ::getaddrinfo(target.host.c_str(), port.c_str(), &hints, &found); rc != 0)
    throw SimulationError(prefix + ::gai_strerror(rc));
  const auto deadline = deadline_after(launch_.timeout_s);
  std::string error = "the name has no address";
  int fd = -1;
  for (const addrinfo* a = found; a != nullptr && fd < 0; a = a->ai_next)
    fd = connect_before(*a, deadline, error);
  ::freeaddrinfo(found);
  if (fd < 0) throw SimulationError(prefix + error);
  request_fd_ = fd;
  reply_fd_ = ::fcntl(fd, F_DUPFD_CLOEXEC, 0);  // both ends are the one socket
  if (reply_fd_ < 0) {
    const int dup_errno = errno;
    close_fds();
    throw SimulationError(prefix + std::strerror(dup_errno));
  }
  open_ = true;
  open_log_file("connected to the simulator at " + address);
}

WorkerProcess::~WorkerProcess() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  close_fds();
}

void WorkerProcess::open_log_file(const std::string& first_line) {
  if (launch_.log_file.empty()) return;
  log_file_fd_ =
      ::open(launch_.log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, kLogFileMode);
  write_log_line(first_line);
}

void WorkerProcess::write_log_line(const std::string& text) {
  if (log_file_fd_ < 0) return;
  const std::string line = "[gin] " + text + "\n";
  [[maybe_unused]] const ssize_t ignored = ::write(log_file_fd_, line.data(), line.size());
}

void WorkerProcess::close_fds() {
  for (int* fd : {&request_fd_, &reply_fd_, &log_fd_, &log_file_fd_})
    if (*fd >= 0) {
      ::close(*fd);
      *fd = -1;
    }
}

void WorkerProcess::drain_log(int wait_ms) {
  if (log_fd_ < 0) return;
  const auto until = Clock::now() + std::chrono::milliseconds(wait_ms);
  char buf[4096];
  while (true) {
    const ssize_t n = ::read(log_fd_, buf, sizeof buf);
    if (n > 0) {
      if (log_file_fd_ >= 0) {
        [[maybe_unused]] const ssize_t ignored = ::write(log_file_fd_, buf, static_cast<size_t>(n));
      }
      for (ssize_t i = 0; i < n; ++i) {
        if (buf[i] != '\n') {
          partial_line_.push_back(buf[i]);
          continue;
        }
        if (!partial_line_.empty()) tail_.push_back(std::move(partial_line_));
        partial_line_.clear();
        if (tail_.size() > kTailLines) tail_.pop_front();
      }
      continue;
    }
    if (n == 0) {  // EOF: every writer (the worker) is gone
      ::close(log_fd_);
      log_fd_ = -1;
      return;
    }
    if (errno == EINTR) continue;
    if (errno != EAGAIN || wait_ms <= 0) return;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
    if (left.count() <= 0) return;
    pollfd p{log_fd_, POLLIN, 0};
    ::poll(&p, 1, static_cast<int>(left.count()));
  }
}

std::string WorkerProcess::last_output() const {
  std::vector<std::string> lines(tail_.begin(), tail_.end());
  if (!partial_line_.empty()) lines.push_back(partial_line_);
  const std::size_t from = lines.size() > kErrorLines ? lines.size() - kErrorLines : 0;
  std::string out;
  for (std::size_t i = from; i < lines.size(); ++i) out += (out.empty() ? "" : " | ") + lines[i];
  return out;
}

std::string WorkerProcess::describe_status(int status) const {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* abbrev = ::sigabbrev_np(sig);
    return "it died by signal " + std::to_string(sig) + " (SIG" + (abbrev ? abbrev : "?") + ", " +
           ::strsignal(sig) + ")";
  }
  if (WIFEXITED(status)) return "it exited with status " + std::to_string(WEXITSTATUS(status));
  return "it ended with wait status " + std::to_string(status);
}

void WorkerProcess::fail_remote(const std::string& cause, const std::string& what) {
  open_ = false;
  awaiting_ = false;
  const std::string message =
      "simulator at " + launch_.address + " lost during " + what + ": " + cause;
  write_log_line(message);
  close_fds();  // the remote session sees the connection end and exits
  throw SimulationError(message);
}

void WorkerProcess::fail(const std::string& cause, const std::string& what, bool by_itself) {
  // A remote worker has no process here to wait for or kill.
  if (!launch_.address.empty()) fail_remote(cause, what);
  const pid_t pid = pid_;
  int status = 0;
  bool reaped = false;
  if (by_itself) {
    // It closed its pipes: it is ending (or ended) on its own; its own status says why.
    const auto until = Clock::now() + std::chrono::milliseconds(kExitGraceMs);
    while (!reaped && Clock::now() < until) {
      const pid_t r = ::waitpid(pid, &status, WNOHANG);
      if (r == pid)
        reaped = true;
      else
        drain_log(10);
    }
  }
  std::string reason = cause;
  if (!reaped) {
    ::kill(pid, SIGKILL);
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (by_itself)
      reason += "; it did not end within 2 s and was killed";
    else
      reason += "; killed";
  } else {
    reason = describe_status(status);
  }
  pid_ = -1;
  open_ = false;
  awaiting_ = false;
  drain_log(kLogDrainMs);
  const std::string output = last_output();
  const std::string message = "simulator process " + std::to_string(pid) + " lost during " + what +
                              ": " + reason +
                              (output.empty() ? "" : "; its last output: " + output);
  write_log_line(message);
  close_fds();
  throw SimulationError(message);
}

protocol::Message WorkerProcess::call(const std::string& request, const std::string& what,
                                      double timeout_s) {
  send(request, what, timeout_s);
  return receive();
}

const char* WorkerProcess::channel_name(bool request) const {
  if (!launch_.address.empty()) return "the connection";
  return request ? "its request pipe" : "its reply pipe";
}

std::string WorkerProcess::no_reply_cause() const {
  return "no reply within " + format_seconds(pending_timeout_s_) + " s (" +
         (launch_.address.empty() ? "hung" : "hung, or the network is down") + ")";
}

bool WorkerProcess::wait_ready(int fd, short events) {
  // Drains the worker's output meanwhile (a full output pipe would block the worker and look
  // like a hang).
  while (true) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - Clock::now());
    if (left.count() < 0) return false;
    pollfd p[2] = {{fd, events, 0}, {log_fd_, POLLIN, 0}};
    const int n = ::poll(p, log_fd_ >= 0 ? 2 : 1, static_cast<int>(left.count()) + 1);
    if (n < 0 && errno != EINTR) return false;
    if (log_fd_ >= 0 && (p[1].revents & (POLLIN | POLLHUP))) drain_log(0);
    if (p[0].revents != 0) return true;
  }
}

void WorkerProcess::send(const std::string& request, const std::string& what, double timeout_s) {
  GIN_CHECK(alive(), "WorkerProcess::send on a simulator process that is gone");
  GIN_CHECK(!awaiting_, "WorkerProcess::send(" << what << ") while the reply to " << pending_what_
                                               << " is awaited");
  pending_timeout_s_ = timeout_s >= 0.0 ? timeout_s : launch_.timeout_s;
  pending_what_ = what;
  deadline_ = deadline_after(pending_timeout_s_);
  std::size_t sent = 0;
  while (sent < request.size()) {
    const ssize_t n = ::write(request_fd_, request.data() + sent, request.size() - sent);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
    } else if (errno == EAGAIN) {
      if (!wait_ready(request_fd_, POLLOUT)) fail(no_reply_cause(), what, false);
    } else if (errno != EINTR) {
      fail(std::string(channel_name(true)) + " failed (" + std::strerror(errno) + ")", what,
           errno == EPIPE);
    }
  }
  awaiting_ = true;
}

protocol::Message WorkerProcess::receive() {
  GIN_CHECK(alive(), "WorkerProcess::receive on a simulator process that is gone");
  GIN_CHECK(awaiting_, "WorkerProcess::receive without a request sent");
  awaiting_ = false;
  const std::string what = pending_what_;
  reply_buffer_.clear();
  std::size_t total = 0;  // header + payload, once the header is in
  char chunk[kReadChunk];
  while (total == 0 || reply_buffer_.size() < total) {
    const ssize_t n = ::read(reply_fd_, chunk, sizeof chunk);
    if (n > 0) {
      reply_buffer_.append(chunk, static_cast<std::size_t>(n));
      if (total == 0 && reply_buffer_.size() >= protocol::kHeaderBytes) {
        try {
          total = protocol::kHeaderBytes + protocol::parse_header(reply_buffer_.data()).length;
        } catch (const protocol::ProtocolError& e) {
          fail(std::string("malformed reply (") + e.what() + ")", what, false);
        }
      }
      if (total > 0 && reply_buffer_.size() > total)
        fail("malformed reply (" + std::to_string(reply_buffer_.size() - total) +
                 " bytes after the message)",
             what, false);
    } else if (n == 0) {
      fail(
          launch_.address.empty() ? "it closed its reply pipe" : "the worker closed the connection",
          what, true);
    } else if (errno == EAGAIN) {
      if (!wait_ready(reply_fd_, POLLIN)) fail(no_reply_cause(), what, false);
    } else if (errno != EINTR) {
      fail(std::string(channel_name(false)) + " failed (" + std::strerror(errno) + ")", what,
           false);
    }
  }
  try {
    return protocol::parse_message(reply_buffer_);
  } catch (const protocol::ProtocolError& e) {
    fail(std::string("malformed reply (") + e.what() + ")", what, false);
  }
}

}  // namespace gin::envs
