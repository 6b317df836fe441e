// Remote simulators (env.workers_at, `gin-env-worker --listen`; envs/navigation_env.h): the
// learner's side against addresses that refuse, never answer or hang up (unit), episodes over
// loopback TCP equal to the pipe worker's and a killed remote worker that costs one episode
// (real SUMO, label sumo), and the same episode between two network namespaces (label slow).
#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "envs/env_pool.h"
#include "envs/navigation_env.h"
#include "envs/worker_process.h"
#include "envs/worker_protocol.h"
#include "gin/config.h"
#include "gin/error.h"
#include "gin/io/host_port.h"
#include "sumo_test_support.h"

namespace {

namespace protocol = gin::envs::protocol;
using gin::envs::EnvPool;
using gin::envs::NavigationEnv;
using gin::envs::SimulatorOptions;
using gin::envs::WorkerLaunch;
using gin::envs::WorkerProcess;
using Clock = std::chrono::steady_clock;

constexpr std::uint64_t kRootSeed = 1;
constexpr std::uint64_t kSeed = 4;
constexpr int kEpisodeSteps = 80;
constexpr int kStepsBeforeKill = 5;
constexpr double kListenerStartSeconds = 20.0;

gin::EnvOptions options() { return gin_test::options_with_npcs(10); }

/// The action of step k: some throttle and a slow weave, so that the ego moves among the NPCs.
std::array<double, 2> action_at(int k) { return {0.5, 0.15 * std::sin(0.1 * k)}; }

/// Every step of episode `seed` (up to kEpisodeSteps) as the bytes of its StepDone message:
/// observations, rewards, costs and infos compared bit for bit.
std::vector<std::string> record(NavigationEnv& env, std::uint64_t seed) {
  std::vector<std::string> steps;
  protocol::ResetReply first;
  first.observation = env.reset(seed);
  steps.push_back(protocol::encode(first));
  for (int k = 0; k < kEpisodeSteps; ++k) {
    protocol::StepReply reply;
    reply.result = env.step(action_at(k));
    steps.push_back(protocol::encode(reply));
    if (reply.result.terminated || reply.result.truncated) break;
  }
  return steps;
}

/// A socket listening on 127.0.0.1 that never accepts: connections complete (the kernel's
/// backlog) and then hear nothing.
struct SilentListener {
  int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  int port = 0;
  SilentListener() {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof a;
    EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    EXPECT_EQ(::listen(fd, 4), 0);
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &length);
    port = ntohs(a.sin_port);
  }
  ~SilentListener() { ::close(fd); }
  std::string address() const { return "127.0.0.1:" + std::to_string(port); }
};

/// A port on 127.0.0.1 that nothing listens on (listened on, then released).
int free_port() { return SilentListener().port; }

/// A `gin-env-worker --listen` child, run as `prefix... gin-env-worker --listen listen` (a
/// prefix such as `ip netns exec NS`, or `sh -c 'sleep 1; exec "$@"' sh` to start it later).
/// address() waits for its first line ("listening on HOST:PORT"); its output goes to a file.
class ListeningWorker {
 public:
  ListeningWorker(const std::vector<std::string>& prefix, const std::string& listen) {
    static int count = 0;
    output_ = ::testing::TempDir() + "gin_listen_" + std::to_string(::getpid()) + "_" +
              std::to_string(count++) + ".out";
    std::vector<std::string> args = prefix;
    for (const std::string a : {std::string(GIN_TEST_ENV_WORKER), std::string("--listen"), listen})
      args.push_back(a);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int out = ::open(output_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const pid_t parent = ::getpid();
    pid_ = ::fork();
    if (pid_ == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive a test that crashed
      if (::getppid() != parent) ::_exit(125);
      ::dup2(out, 1);
      ::execvp(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(out);
  }
  ~ListeningWorker() { kill(); }
  ListeningWorker(const ListeningWorker&) = delete;
  ListeningWorker& operator=(const ListeningWorker&) = delete;

  /// "HOST:PORT" it listens on; "" when it did not say so within kListenerStartSeconds.
  std::string address() {
    const std::string marker = "listening on ";
    const auto until = Clock::now() + std::chrono::duration<double>(kListenerStartSeconds);
    while (address_.empty() && Clock::now() < until) {
      std::ifstream in(output_);
      std::string line;
      if (std::getline(in, line) && !in.eof() && line.find(marker) != std::string::npos) {
        const std::size_t from = line.find(marker) + marker.size();
        address_ = line.substr(from, line.find(' ', from) - from);
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    }
    return address_;
  }
  /// Kills the listener (its sessions die with it) and reaps it.
  void kill() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
  std::string output_;
  std::string address_;
};

std::string simulation_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const gin::SimulationError& e) {
    return e.what();
  }
  return "";
}

// ---- the learner's side, no SUMO ----------------------------------------------------------

TEST(RemoteWorkerConfig, WorkersAtIsCheckedWhereTheConfigIsRead) {
  const auto error = [](const std::string& value) {
    try {
      gin::parse_config("env:\n  workers_at: \"" + value + "\"\n", "exp.yaml");
    } catch (const gin::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("10.0.0.2:7000, sim-b:7001,[::1]:7002"), "");
  EXPECT_EQ(error(""), "");
  EXPECT_EQ(error("sim-a"), "exp.yaml:2: env.workers_at: 'sim-a': expected HOST:PORT");
  EXPECT_NE(error("sim-a:70000").find("port 70000 is out of range: allowed 1..65535"),
            std::string::npos);
  EXPECT_NE(error("sim-a:7000,,sim-b:7000").find("an empty entry"), std::string::npos);
  EXPECT_NE(error("sim-a:0").find("out of range"), std::string::npos);
  const auto list = gin::io::parse_host_port_list("10.0.0.2:7000, [::1]:7002");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].host, "10.0.0.2");
  EXPECT_EQ(list[1].text(), "[::1]:7002");
  EXPECT_EQ(gin::io::parse_host_port("7000", true).text(), "0.0.0.0:7000");
}

TEST(RemoteWorker, RefusedAddressIsRetriedWithBackoffThenNamedInTheError) {
  gin::EnvOptions o = options();
  const std::string address = "127.0.0.1:" + std::to_string(free_port());
  o.workers_at = address;
  o.workers_reconnect_s = 1.0;
  std::vector<std::string> notes;
  SimulatorOptions simulator;
  simulator.notice = [&](const std::string& line) { notes.push_back(line); };
  const auto t0 = Clock::now();
  const std::string err = simulation_error([&] { NavigationEnv env(o, kRootSeed, simulator); });
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_NE(err.find("cannot connect to the simulator at " + address + ": Connection refused"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("env.workers_reconnect_s 1)"), std::string::npos) << err;
  EXPECT_GE(s, 1.0);
  EXPECT_LT(s, 5.0);
  // 0.25 + 0.5 s, then the rest of the second: three waits (two when a sleep overran), each
  // one announced.
  ASSERT_GE(notes.size(), 2u);
  EXPECT_LE(notes.size(), 3u);
  EXPECT_NE(notes[0].find("trying again in 0.25 s"), std::string::npos) << notes[0];
  EXPECT_NE(notes[1].find("trying again in 0.5 s"), std::string::npos) << notes[1];
}

TEST(RemoteWorker, SilentWorkerTimesOutNamingTheAddress) {
  SilentListener silent;
  WorkerLaunch launch;
  launch.address = silent.address();
  launch.timeout_s = 0.5;
  WorkerProcess w(launch);
  EXPECT_TRUE(w.alive());
  EXPECT_EQ(w.pid(), -1);
  const std::string err =
      simulation_error([&] { w.call(protocol::encode(protocol::StepRequest{}), "step 7"); });
  EXPECT_EQ(err, "simulator at " + silent.address() +
                     " lost during step 7: no reply within 0.5 s (hung, or the network is down)");
  EXPECT_FALSE(w.alive());
}

TEST(RemoteWorker, ConnectionClosedByTheWorkerIsALostSimulator) {
  SilentListener listener;
  WorkerLaunch launch;
  launch.address = listener.address();
  WorkerProcess w(launch);
  const int accepted = ::accept(listener.fd, nullptr, nullptr);
  ASSERT_GE(accepted, 0);
  ::close(accepted);
  const std::string err =
      simulation_error([&] { w.call(protocol::encode(protocol::StepRequest{}), "step 3"); });
  // A FIN read as EOF, or the reset that answers the request written after it.
  const std::string lost = "simulator at " + listener.address() + " lost during step 3: ";
  EXPECT_TRUE(err == lost + "the worker closed the connection" ||
              err == lost + "the connection failed (Connection reset by peer)")
      << err;
}

// The listener's session replies a protocol violation as an Error message (the learner of
// another machine does not see its stderr), here a request built from another schema.
TEST(RemoteWorker, ListenerRepliesAForeignSchemaAsAnError) {
  ListeningWorker worker({}, "127.0.0.1:0");
  const std::string address = worker.address();
  ASSERT_FALSE(address.empty());
  WorkerLaunch launch;
  launch.address = address;
  launch.timeout_s = 10.0;
  WorkerProcess w(launch);
  std::string foreign = protocol::encode(protocol::NpcStatesRequest{});
  foreign[12] = static_cast<char>(foreign[12] ^ 0x5a);  // the schema id's first byte
  const protocol::Message reply = w.call(foreign, "start-up");
  const auto error = protocol::decode<protocol::ErrorReply>(reply);
  EXPECT_NE(error.message.find("schema"), std::string::npos) << error.message;
}

// ---- real SUMO behind the listener ----------------------------------------------------------

TEST(RemoteSumo, LoopbackEpisodesEqualThePipeWorkers) {
  ListeningWorker worker({}, "127.0.0.1:0");
  NavigationEnv local(options(), kRootSeed);
  const std::vector<std::string> expected = record(local, kSeed);
  const std::vector<std::string> expected_next = record(local, kSeed + 1);
  ASSERT_GT(expected.size(), 10u);

  gin::EnvOptions o = options();
  o.workers_at = worker.address();
  ASSERT_FALSE(o.workers_at.empty());
  NavigationEnv remote(o, kRootSeed);
  EXPECT_EQ(remote.simulator_pid(), -1);
  EXPECT_EQ(remote.simulator_address(), o.workers_at);
  EXPECT_EQ(remote.network().lanes().size(), local.network().lanes().size());
  EXPECT_EQ(record(remote, kSeed), expected);
  EXPECT_EQ(record(remote, kSeed + 1), expected_next);

  // Two environments on one address: two sessions of the listener, stepped at once.
  EnvPool pool(o, kRootSeed, 2);
  EXPECT_EQ(pool.env(1).simulator_address(), o.workers_at);
  const auto resets = pool.reset({{0, kSeed}, {1, kSeed + 1}});
  ASSERT_TRUE(resets[0].ok() && resets[1].ok()) << resets[0].error << resets[1].error;
  std::vector<std::vector<std::string>> got(2);
  for (int e = 0; e < 2; ++e) {
    protocol::ResetReply first;
    first.observation = resets[static_cast<std::size_t>(e)].observation;
    got[static_cast<std::size_t>(e)].push_back(protocol::encode(first));
  }
  for (int k = 0; k < kEpisodeSteps; ++k) {
    std::vector<EnvPool::StepRequest> requests;
    for (int e = 0; e < 2; ++e)
      if (!pool.env(e).episode_done()) requests.push_back({e, action_at(k)});
    if (requests.empty()) break;
    const auto outcomes = pool.step(requests);
    for (std::size_t i = 0; i < requests.size(); ++i) {
      ASSERT_TRUE(outcomes[i].ok()) << outcomes[i].error;
      protocol::StepReply reply;
      reply.result = outcomes[i].result;
      got[static_cast<std::size_t>(requests[i].env)].push_back(protocol::encode(reply));
    }
  }
  EXPECT_EQ(got[0], expected);
  EXPECT_EQ(got[1], expected_next);
}

TEST(RemoteSumo, KilledWorkerCostsOneEpisodeAndTheEnvReconnectsWhenItIsBack) {
  NavigationEnv local(options(), kRootSeed);
  const std::vector<std::string> expected = record(local, kSeed);

  auto worker = std::make_unique<ListeningWorker>(std::vector<std::string>{}, "127.0.0.1:0");
  gin::EnvOptions o = options();
  o.workers_at = worker->address();
  ASSERT_FALSE(o.workers_at.empty());
  std::vector<std::string> notes;
  SimulatorOptions simulator;
  simulator.notice = [&](const std::string& line) { notes.push_back(line); };
  simulator.log_file = ::testing::TempDir() + "gin_remote_" + std::to_string(::getpid()) + ".log";
  EnvPool pool(o, kRootSeed, 1, simulator);
  ASSERT_TRUE(pool.reset({{0, kSeed + 1}})[0].ok());
  for (int k = 0; k < kStepsBeforeKill; ++k) ASSERT_TRUE(pool.step({{0, action_at(k)}})[0].ok());

  worker->kill();
  const auto lost = pool.step({{0, action_at(kStepsBeforeKill)}});
  ASSERT_FALSE(lost[0].ok());  // the episode runners end it as sim_error
  EXPECT_NE(lost[0].error.find("simulator at " + o.workers_at + " lost during step 6: "),
            std::string::npos)
      << lost[0].error;
  EXPECT_TRUE(pool.env(0).episode_done());

  // The worker comes back on its port a second later, while the next reset is retrying.
  worker = std::make_unique<ListeningWorker>(
      std::vector<std::string>{"/bin/sh", "-c", "sleep 1; exec \"$@\"", "sh"}, o.workers_at);
  EXPECT_EQ(record(pool.env(0), kSeed), expected);
  EXPECT_EQ(pool.env(0).simulator_starts(), 2);
  ASSERT_GE(notes.size(), 2u);
  EXPECT_NE(notes.front().find("cannot connect to the simulator at " + o.workers_at),
            std::string::npos)
      << notes.front();
  EXPECT_NE(notes.back().find("reached the simulator at " + o.workers_at), std::string::npos)
      << notes.back();
  std::ifstream log(simulator.log_file);
  std::stringstream text;
  text << log.rdbuf();
  EXPECT_NE(text.str().find("[gin] simulator at " + o.workers_at + " lost during step 6"),
            std::string::npos)
      << text.str();
}

// ---- two network namespaces ----------------------------------------------------------------

/// Two network namespaces joined by a veth pair, a.b.c.1 in `a` and a.b.c.2 in `b`; removed
/// again by the destructor. error() says why they could not be made.
class NamespacePair {
 public:
  static constexpr const char* kAddressA = "10.213.7.1";
  static constexpr const char* kAddressB = "10.213.7.2";

  NamespacePair() {
    const std::string id = std::to_string(::getpid() % 100000);
    a_ = "gin_a_" + id;
    b_ = "gin_b_" + id;
    veth_a_ = "gva" + id;
    const std::string& veth_a = veth_a_;
    const std::string veth_b = "gvb" + id;
    const std::vector<std::string> steps = {
        "ip netns add " + a_,
        "ip netns add " + b_,
        "ip link add " + veth_a + " type veth peer name " + veth_b,
        "ip link set " + veth_a + " netns " + a_,
        "ip link set " + veth_b + " netns " + b_,
        "ip -n " + a_ + " addr add " + kAddressA + "/24 dev " + veth_a,
        "ip -n " + b_ + " addr add " + kAddressB + "/24 dev " + veth_b,
        "ip -n " + a_ + " link set " + veth_a + " up",
        "ip -n " + b_ + " link set " + veth_b + " up",
        "ip -n " + a_ + " link set lo up",
    };
    for (const auto& step : steps)
      if (std::system((step + " 2>/dev/null").c_str()) != 0) {
        error_ = "'" + step + "' failed";
        return;
      }
  }
  ~NamespacePair() {
    // Deleting a namespace deletes its end of the veth pair and so the pair; the link is
    // deleted by name in case it never left this namespace.
    for (const std::string& command :
         {"ip netns del " + a_, "ip netns del " + b_, "ip link del " + veth_a_}) {
      [[maybe_unused]] const int ignored = std::system((command + " 2>/dev/null").c_str());
    }
  }
  const std::string& error() const { return error_; }
  const std::string& a() const { return a_; }
  const std::string& b() const { return b_; }

 private:
  std::string a_, b_, veth_a_, error_;
};

/// The calling thread in network namespace `name` until destroyed (sockets it opens meanwhile
/// belong to that namespace).
class InNamespace {
 public:
  explicit InNamespace(const std::string& name)
      : own_(::open("/proc/thread-self/ns/net", O_RDONLY | O_CLOEXEC)) {
    const int target = ::open(("/run/netns/" + name).c_str(), O_RDONLY | O_CLOEXEC);
    entered_ = target >= 0 && ::setns(target, CLONE_NEWNET) == 0;
    if (target >= 0) ::close(target);
  }
  ~InNamespace() {
    if (entered_) EXPECT_EQ(::setns(own_, CLONE_NEWNET), 0);
    ::close(own_);
  }
  bool entered() const { return entered_; }

 private:
  int own_;
  bool entered_ = false;
};

TEST(RemoteSimulatorSlow, EpisodeRunsBetweenTwoNetworkNamespaces) {
  NamespacePair ns;
  if (!ns.error().empty())
    GTEST_SKIP() << "network namespaces cannot be made here (" << ns.error() << ", needs root)";
  NavigationEnv local(options(), kRootSeed);
  const std::vector<std::string> expected = record(local, kSeed);

  ListeningWorker worker({"ip", "netns", "exec", ns.a()},
                         std::string(NamespacePair::kAddressA) + ":0");
  gin::EnvOptions o = options();
  o.workers_at = worker.address();
  ASSERT_EQ(o.workers_at.rfind(std::string(NamespacePair::kAddressA) + ":", 0), 0u) << o.workers_at;
  // The test's own namespace has no route to the worker's: only namespace b reaches it.
  gin::EnvOptions from_here = o;
  from_here.workers_reconnect_s = 0.0;
  from_here.sim_timeout_s = 1.0;
  EXPECT_NE(simulation_error([&] {
              NavigationEnv unreachable(from_here, kRootSeed);
            }).find("cannot connect to the simulator at " + o.workers_at),
            std::string::npos);

  InNamespace in_b(ns.b());
  ASSERT_TRUE(in_b.entered());
  NavigationEnv remote(o, kRootSeed);
  EXPECT_EQ(record(remote, kSeed), expected);
}

}  // namespace
