// gin-env-worker: the simulator process behind gin::envs::NavigationEnv. It owns libsumo and one
// InProcessEnv and serves the learner's requests (envs/worker_protocol.h) on fd 3, replying on
// fd 4, one at a time, until fd 3 reaches EOF. Started by envs/worker_process.cpp (fork +
// exec, with --parent-pid); its stdout and stderr are the learner's log pipe.
//
// Remote simulators (env.workers_at): `gin-env-worker --listen [HOST:]PORT` accepts learners'
// TCP connections and forks one session process per connection, which serves that connection
// exactly as a pipe worker serves its pipes and exits when the learner disconnects or SUMO
// crashes; the listener itself never starts SUMO, so it outlives every session and every
// learner. Sessions die with the listener (PR_SET_PDEATHSIG). Its first line on stdout is
// "gin-env-worker: listening on HOST:PORT" (the port it got, for --listen 0); sessions that
// start and end are logged on stderr, and SUMO's messages of every session go to its output.
//
// Why a process of its own: SUMO 1.15 (Debian, assertions on) aborts or crashes inside libsumo
// a few times per 10 000 training steps; here that ends this process, and the learner ends the
// episode as "sim_error" and starts a new worker, keeping its replay (docs/ARCHITECTURE.md).
//
// Exceptions thrown by the environment are replied as Error messages (the learner rethrows the
// same class) and the worker carries on; a protocol violation ends it with kExitProtocol.
// Fault points (gin/fault.h): env_worker.init, env_worker.reset, env_worker.step.
#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "envs/sumo/in_process_env.h"
#include "envs/sumo/sumo_session.h"
#include "envs/worker_protocol.h"
#include "gin/error.h"
#include "gin/fault.h"
#include "gin/io/host_port.h"

namespace {

namespace protocol = gin::envs::protocol;

constexpr int kRequestFd = 3;  // envs/worker_process.cpp puts the pipes there
constexpr int kReplyFd = 4;
constexpr int kExitUsage = 64;
constexpr int kExitProtocol = 3;
constexpr int kExitParentGone = 125;
constexpr int kExitListenFailed = 2;
constexpr int kListenBacklog = 64;
constexpr int kReapIntervalMs = 1000;  // the listener looks for ended sessions this often

/// Reads exactly n bytes; false at EOF before the first byte, throws on EOF inside.
bool read_exactly(int fd, char* out, std::size_t n, const char* what) {
  std::size_t got = 0;
  while (got < n) {
    const ssize_t r = ::read(fd, out + got, n - got);
    if (r > 0) {
      got += static_cast<std::size_t>(r);
    } else if (r == 0) {
      if (got == 0) return false;
      throw protocol::ProtocolError(std::string("requests ended inside a message (") + what + ": " +
                                    std::to_string(got) + " of " + std::to_string(n) + " bytes)");
    } else if (errno != EINTR) {
      throw protocol::ProtocolError(std::string("cannot read a request: ") + std::strerror(errno));
    }
  }
  return true;
}

bool read_request(int fd, protocol::Message& m) {
  char header[protocol::kHeaderBytes];
  if (!read_exactly(fd, header, sizeof header, "header")) return false;
  const protocol::Header h = protocol::parse_header(header);
  m.type = h.type;
  m.payload.resize(h.length);
  if (h.length > 0 && !read_exactly(fd, m.payload.data(), h.length, "payload"))
    throw protocol::ProtocolError("requests ended before the payload");
  return true;
}

void send(int fd, const std::string& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + sent, bytes.size() - sent);
    if (n > 0)
      sent += static_cast<std::size_t>(n);
    else if (errno != EINTR)
      throw protocol::ProtocolError(std::string("cannot write a reply: ") + std::strerror(errno));
  }
}

protocol::ErrorReply error_reply(const std::exception& e) {
  protocol::ErrorReply r;
  r.message = e.what();
  if (dynamic_cast<const gin::SimulationError*>(&e))
    r.kind = protocol::ErrorReply::Kind::kSimulation;
  else if (dynamic_cast<const gin::DataError*>(&e))
    r.kind = protocol::ErrorReply::Kind::kData;
  else if (dynamic_cast<const gin::ConfigError*>(&e))
    r.kind = protocol::ErrorReply::Kind::kConfig;
  return r;
}

std::string serve_one(const protocol::Message& m, std::unique_ptr<gin::envs::InProcessEnv>& env) {
  using protocol::MessageType;
  if (m.type != MessageType::kInit && !env)
    throw protocol::ProtocolError(protocol::message_name(static_cast<std::uint16_t>(m.type)) +
                                  " before Init");
  switch (m.type) {
    case MessageType::kInit: {
      const auto init = protocol::decode<protocol::InitRequest>(m);
      gin::fault::point("env_worker.init");
      env.reset();
      env = std::make_unique<gin::envs::InProcessEnv>(init.options, init.root_seed);
      protocol::ReadyReply ready;
      ready.lanes = env->network().lanes();
      ready.edges = env->network().edges();
      return protocol::encode(ready);
    }
    case MessageType::kReset: {
      const auto req = protocol::decode<protocol::ResetRequest>(m);
      gin::fault::point("env_worker.reset");
      protocol::ResetReply reply;
      reply.observation = req.staged ? env->reset(req.seed, req.scenario) : env->reset(req.seed);
      reply.route = env->route();
      reply.route_edges = env->route_edges();
      reply.live_npcs = env->live_npc_count();
      return protocol::encode(reply);
    }
    case MessageType::kStep: {
      const auto req = protocol::decode<protocol::StepRequest>(m);
      gin::fault::point("env_worker.step");
      protocol::StepReply reply;
      reply.result = env->step(req.action);
      reply.live_npcs = env->live_npc_count();
      return protocol::encode(reply);
    }
    case MessageType::kInjectFault: {
      const auto req = protocol::decode<protocol::InjectFaultRequest>(m);
      env->inject_fault(req.at_step, req.kind);
      return protocol::encode(protocol::AckReply{});
    }
    case MessageType::kNpcStates: {
      protocol::decode<protocol::NpcStatesRequest>(m);
      protocol::NpcStatesReply reply;
      reply.npcs = env->npc_states();
      return protocol::encode(reply);
    }
    default:
      throw protocol::ProtocolError("unexpected " +
                                    protocol::message_name(static_cast<std::uint16_t>(m.type)) +
                                    " message (a reply type) from the learner");
  }
}

/// Serves one learner's requests from `request_fd`, replying on `reply_fd`, until the requests
/// end; the exit status. A protocol violation ends it (kExitProtocol) with the reason on
/// stderr; `reply_violation` also replies it as an Error first, for a learner on another
/// machine, which does not see this process's output.
int serve(int request_fd, int reply_fd, bool reply_violation) {
  std::unique_ptr<gin::envs::InProcessEnv> env;
  try {
    protocol::Message m;
    while (read_request(request_fd, m)) {
      std::string reply;
      try {
        reply = serve_one(m, env);
      } catch (const protocol::ProtocolError&) {
        throw;
      } catch (const std::exception& e) {
        reply = protocol::encode(error_reply(e));
      }
      send(reply_fd, reply);
    }
  } catch (const protocol::ProtocolError& e) {
    std::fprintf(stderr, "gin-env-worker: %s\n", e.what());
    if (reply_violation) {
      try {
        send(reply_fd, protocol::encode(error_reply(e)));
      } catch (const protocol::ProtocolError&) {  // the learner is gone already
      }
    }
    return kExitProtocol;
  }
  return 0;
}

/// "HOST:PORT" of a socket address.
std::string address_text(const sockaddr_storage& a) {
  char host[NI_MAXHOST] = "?", port[NI_MAXSERV] = "?";
  ::getnameinfo(reinterpret_cast<const sockaddr*>(&a), sizeof a, host, sizeof host, port,
                sizeof port, NI_NUMERICHOST | NI_NUMERICSERV);
  gin::io::HostPort hp;
  hp.host = host;
  hp.port = std::atoi(port);
  return hp.text();
}

/// A listening socket on `where`; throws std::runtime_error saying why not.
int open_listener(const gin::io::HostPort& where) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(where.port);
  if (const int rc = ::getaddrinfo(where.host.c_str(), port.c_str(), &hints, &found); rc != 0)
    throw std::runtime_error(where.text() + ": " + ::gai_strerror(rc));
  std::string error = "no address";
  int fd = -1;
  for (const addrinfo* a = found; a != nullptr && fd < 0; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) {
      error = std::strerror(errno);
      continue;
    }
    // A listener restarted on its port must not wait for the old connections' TIME_WAIT.
    const int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (::bind(fd, a->ai_addr, a->ai_addrlen) != 0 || ::listen(fd, kListenBacklog) != 0) {
      error = std::strerror(errno);
      ::close(fd);
      fd = -1;
    }
  }
  ::freeaddrinfo(found);
  if (fd < 0) throw std::runtime_error("cannot listen on " + where.text() + ": " + error);
  return fd;
}

/// Logs and reaps the sessions that ended.
void reap_sessions(std::map<pid_t, std::string>& sessions) {
  int status = 0;
  for (pid_t pid; (pid = ::waitpid(-1, &status, WNOHANG)) > 0;) {
    const auto it = sessions.find(pid);
    const std::string peer = it == sessions.end() ? "?" : it->second;
    if (it != sessions.end()) sessions.erase(it);
    if (WIFSIGNALED(status))
      std::fprintf(stderr, "gin-env-worker: session %d (%s) died by signal %d (%s)\n",
                   static_cast<int>(pid), peer.c_str(), WTERMSIG(status),
                   ::strsignal(WTERMSIG(status)));
    else
      std::fprintf(stderr, "gin-env-worker: session %d (%s) ended with status %d\n",
                   static_cast<int>(pid), peer.c_str(), WEXITSTATUS(status));
  }
}

/// The session process of one connection: serves it and exits.
[[noreturn]] void run_session(int connection, pid_t listener) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != listener) ::_exit(kExitParentGone);
  const int one = 1;
  ::setsockopt(connection, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  std::exit(serve(connection, connection, true));
}

/// --listen: accepts connections for ever, one session process each.
int listen_and_serve(const std::string& where_text) {
  gin::io::HostPort where;
  int listener = -1;
  try {
    where = gin::io::parse_host_port(where_text, true);
    listener = open_listener(where);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gin-env-worker: --listen %s\n", e.what());
    return kExitListenFailed;
  }
  // A session writing to a learner that vanished gets EPIPE (and ends), not SIGPIPE.
  ::signal(SIGPIPE, SIG_IGN);
  sockaddr_storage bound{};
  socklen_t length = sizeof bound;
  ::getsockname(listener, reinterpret_cast<sockaddr*>(&bound), &length);
  std::printf("gin-env-worker: listening on %s (one simulator process per connection)\n",
              address_text(bound).c_str());
  std::fflush(stdout);
  std::map<pid_t, std::string> sessions;
  const pid_t self = ::getpid();
  while (true) {
    pollfd p{listener, POLLIN, 0};
    const int ready = ::poll(&p, 1, kReapIntervalMs);
    reap_sessions(sessions);
    if (ready <= 0) continue;
    sockaddr_storage peer{};
    socklen_t peer_length = sizeof peer;
    const int connection =
        ::accept4(listener, reinterpret_cast<sockaddr*>(&peer), &peer_length, SOCK_CLOEXEC);
    if (connection < 0) continue;  // the peer gave up already, or EINTR
    std::fflush(nullptr);          // nothing buffered may be written twice
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::close(listener);
      run_session(connection, self);
    }
    ::close(connection);
    const std::string from = address_text(peer);
    if (pid < 0) {
      std::fprintf(stderr, "gin-env-worker: cannot start a session for %s: %s\n", from.c_str(),
                   std::strerror(errno));
      continue;
    }
    sessions[pid] = from;
    std::fprintf(stderr, "gin-env-worker: session %d serves %s\n", static_cast<int>(pid),
                 from.c_str());
  }
}

constexpr const char* kUsage =
    "usage: gin-env-worker --listen [HOST:]PORT [--gui]\n"
    "         serve learners over TCP (env.workers_at), one simulator process per connection\n"
    "       gin-env-worker --parent-pid PID [--gui]\n"
    "         started by gin (envs/worker_process.cpp): requests on fd 3, replies on fd 4\n"
    "       --gui: sumo-gui instead of sumo\n";

}  // namespace

int main(int argc, char** argv) {
  long parent = -1;
  std::string listen;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--parent-pid") == 0 && i + 1 < argc)
      parent = std::atol(argv[++i]);
    else if (std::strcmp(argv[i], "--listen") == 0 && i + 1 < argc)
      listen = argv[++i];
    else if (std::strcmp(argv[i], "--gui") == 0)
      gin::envs::SumoSession::use_gui(true);
    else {
      std::fprintf(stderr, "gin-env-worker: unknown argument '%s'\n%s", argv[i], kUsage);
      return kExitUsage;
    }
  }
  if (!listen.empty()) return listen_and_serve(listen);
  if (parent <= 0) {
    std::fprintf(stderr, "gin-env-worker: %s", kUsage);
    return kExitUsage;
  }
  // PR_SET_PDEATHSIG was set before exec; a learner that died before it was set is seen here.
  if (::getppid() != static_cast<pid_t>(parent)) return kExitParentGone;
  return serve(kRequestFd, kReplyFd, false);
}
