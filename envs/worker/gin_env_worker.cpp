// gin-env-worker: the simulator process behind gin::envs::NavigationEnv. It owns libsumo and one
// InProcessEnv and serves the learner's requests (envs/worker_protocol.h) on fd 3, replying on
// fd 4, one at a time, until fd 3 reaches EOF. Started only by envs/worker_process.cpp (fork +
// exec, with --parent-pid); its stdout and stderr are the learner's log pipe.
//
// Why a process of its own: SUMO 1.15 (Debian, assertions on) aborts or crashes inside libsumo
// a few times per 10 000 training steps; here that ends this process, and the learner ends the
// episode as "sim_error" and starts a new worker, keeping its replay (docs/ARCHITECTURE.md).
//
// Exceptions thrown by the environment are replied as Error messages (the learner rethrows the
// same class) and the worker carries on; a protocol violation ends it with kExitProtocol.
// Fault points (gin/fault.h): env_worker.init, env_worker.reset, env_worker.step.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "envs/sumo/in_process_env.h"
#include "envs/sumo/sumo_session.h"
#include "envs/worker_protocol.h"
#include "gin/error.h"
#include "gin/fault.h"

namespace {

namespace protocol = gin::envs::protocol;

constexpr int kRequestFd = 3;  // envs/worker_process.cpp puts the pipes there
constexpr int kReplyFd = 4;
constexpr int kExitUsage = 64;
constexpr int kExitProtocol = 3;
constexpr int kExitParentGone = 125;

/// Reads exactly n bytes; false at EOF before the first byte, throws on EOF inside.
bool read_exactly(int fd, char* out, std::size_t n, const char* what) {
  std::size_t got = 0;
  while (got < n) {
    const ssize_t r = ::read(fd, out + got, n - got);
    if (r > 0) {
      got += static_cast<std::size_t>(r);
    } else if (r == 0) {
      if (got == 0) return false;
      throw protocol::ProtocolError(std::string("request pipe closed inside a message (") + what +
                                    ": " + std::to_string(got) + " of " + std::to_string(n) +
                                    " bytes)");
    } else if (errno != EINTR) {
      throw protocol::ProtocolError(std::string("cannot read a request: ") + std::strerror(errno));
    }
  }
  return true;
}

bool read_request(protocol::Message& m) {
  char header[protocol::kHeaderBytes];
  if (!read_exactly(kRequestFd, header, sizeof header, "header")) return false;
  const protocol::Header h = protocol::parse_header(header);
  m.type = h.type;
  m.payload.resize(h.length);
  if (h.length > 0 && !read_exactly(kRequestFd, m.payload.data(), h.length, "payload"))
    throw protocol::ProtocolError("request pipe closed before the payload");
  return true;
}

void send(const std::string& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::write(kReplyFd, bytes.data() + sent, bytes.size() - sent);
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

}  // namespace

int main(int argc, char** argv) {
  long parent = -1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--parent-pid") == 0 && i + 1 < argc) parent = std::atol(argv[i + 1]);
    if (std::strcmp(argv[i], "--gui") == 0) gin::envs::SumoSession::use_gui(true);
  }
  if (parent <= 0) {
    std::fprintf(stderr,
                 "gin-env-worker: started by gin (envs/worker_process.cpp) only; "
                 "usage: gin-env-worker --parent-pid PID [--gui] (requests on fd 3, replies on fd "
                 "4; --gui: sumo-gui instead of sumo)\n");
    return kExitUsage;
  }
  // PR_SET_PDEATHSIG was set before exec; a learner that died before it was set is seen here.
  if (::getppid() != static_cast<pid_t>(parent)) return kExitParentGone;

  std::unique_ptr<gin::envs::InProcessEnv> env;
  try {
    protocol::Message m;
    while (read_request(m)) {
      std::string reply;
      try {
        reply = serve_one(m, env);
      } catch (const protocol::ProtocolError&) {
        throw;
      } catch (const std::exception& e) {
        reply = protocol::encode(error_reply(e));
      }
      send(reply);
    }
  } catch (const protocol::ProtocolError& e) {
    std::fprintf(stderr, "gin-env-worker: %s\n", e.what());
    return kExitProtocol;
  }
  return 0;
}
