#include "gin/fault.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "gin/error.h"

namespace gin::fault {
namespace {

constexpr int kTraceFileMode = 0644;

struct State {
  bool active = false;  // any variable set: the fast path tests only this
  std::string kill_name;
  long kill_at = 0;         // 0: no kill point
  std::string signal_name;  // GIN_FAULT_SIGNAL_AT's point
  long signal_at = 0;       // 0: no signal point
  int signal = 0;
  std::atomic<long> signal_hits{0};
  int trace_fd = -1;
  std::atomic<long> hits{0};

  ~State() {
    if (trace_fd >= 0) ::close(trace_fd);
  }
};

std::unique_ptr<State> read_environment() {
  auto s = std::make_unique<State>();
  if (const char* v = std::getenv(kKillAtVariable); v && *v) {
    const std::string spec(v);
    const auto colon = spec.rfind(':');
    char* end = nullptr;
    const long n = colon == std::string::npos ? 0 : std::strtol(spec.c_str() + colon + 1, &end, 10);
    if (colon == 0 || n < 1 || !end || *end != '\0')
      throw Error(std::string(kKillAtVariable) + "=" + spec +
                  ": expected NAME:N, the point's name and the hit (N >= 1) that kills");
    s->kill_name = spec.substr(0, colon);
    s->kill_at = n;
  }
  if (const char* v = std::getenv(kSignalAtVariable); v && *v) {
    const std::string spec(v);
    const auto last = spec.rfind(':');
    const auto middle =
        last == std::string::npos || last == 0 ? std::string::npos : spec.rfind(':', last - 1);
    const std::string hit =
        middle == std::string::npos ? std::string() : spec.substr(middle + 1, last - middle - 1);
    char* end = nullptr;
    const long n = hit.empty() ? 0 : std::strtol(hit.c_str(), &end, 10);
    const int sig = last == std::string::npos ? -1 : signal_from_name(spec.substr(last + 1));
    if (middle == std::string::npos || middle == 0 || n < 1 || !end || *end != '\0' || sig <= 0)
      throw Error(std::string(kSignalAtVariable) + "=" + spec +
                  ": expected NAME:N:SIGNAL, the point's name, the hit (N >= 1) and a signal "
                  "(ABRT, SEGV, KILL, ... or a number)");
    s->signal_name = spec.substr(0, middle);
    s->signal_at = n;
    s->signal = sig;
  }
  if (const char* path = std::getenv(kTraceVariable); path && *path) {
    // O_CLOEXEC: processes this one starts (gin sweep, --restarts) open their own.
    s->trace_fd = ::open(path, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, kTraceFileMode);
    if (s->trace_fd < 0)
      throw Error(std::string(kTraceVariable) + "=" + path +
                  ": cannot open the trace file: " + std::strerror(errno));
  }
  s->active = s->kill_at > 0 || s->signal_at > 0 || s->trace_fd >= 0;
  return s;
}

std::unique_ptr<State>& current() {
  static std::unique_ptr<State> s = read_environment();
  return s;
}

void trace(int fd, const char* name) {
  const std::string line = std::string(name) + "\n";
  // Best effort: a short or failed write only makes the trace shorter, never the run fail.
  [[maybe_unused]] const ssize_t written = ::write(fd, line.data(), line.size());
}

}  // namespace

void point(const char* name) {
  State& s = *current();
  if (!s.active) return;
  if (s.trace_fd >= 0) trace(s.trace_fd, name);
  if (s.kill_at > 0 && s.kill_name == name && s.hits.fetch_add(1) + 1 == s.kill_at)
    ::raise(SIGKILL);
  if (s.signal_at > 0 && s.signal_name == name && s.signal_hits.fetch_add(1) + 1 == s.signal_at) {
    // The default action, unblocked: the process ends by this signal as if the fault were real.
    ::signal(s.signal, SIG_DFL);
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, s.signal);
    ::sigprocmask(SIG_UNBLOCK, &set, nullptr);
    ::raise(s.signal);
  }
}

int signal_from_name(const std::string& name) {
  if (name.empty()) return -1;
  if (name.find_first_not_of("0123456789") == std::string::npos) {
    const long n = std::strtol(name.c_str(), nullptr, 10);
    return n > 0 && n < NSIG ? static_cast<int>(n) : -1;
  }
  const std::string bare = name.rfind("SIG", 0) == 0 ? name.substr(3) : name;
  for (int sig = 1; sig < NSIG; ++sig) {
    const char* abbrev = ::sigabbrev_np(sig);
    if (abbrev != nullptr && bare == abbrev) return sig;
  }
  return -1;
}

std::string text_setting(const char* name) {
  const std::string variable = std::string("GIN_FAULT_") + name;
  const char* v = std::getenv(variable.c_str());
  return v ? v : "";
}

long setting(const char* name) {
  const std::string text = text_setting(name);
  if (text.empty()) return -1;
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || end == nullptr || *end != '\0' || n < 0 ||
      text.find_first_not_of("0123456789") != std::string::npos)
    throw Error(std::string("GIN_FAULT_") + name + "=" + text +
                ": expected a non-negative integer");
  return n;
}

long kill_point_hits() { return current()->hits.load(); }

void reload_from_environment() { current() = read_environment(); }

}  // namespace gin::fault
