// The learner's side of a simulator process (envs/worker_process.h) against stand-in workers
// written as shell scripts: garbage replies, exits, hangs and output all become one
// SimulationError saying what happened (unit: no SUMO).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>

#include "envs/worker_process.h"
#include "envs/worker_protocol.h"

namespace {

namespace protocol = gin::envs::protocol;
using gin::envs::WorkerLaunch;
using gin::envs::WorkerProcess;

/// A stand-in worker: `body` runs in sh with the request pipe on fd 3 and the reply pipe on 4.
std::string script(const std::string& name, const std::string& body) {
  const std::string path =
      ::testing::TempDir() + "gin_fake_worker_" + name + "_" + std::to_string(::getpid());
  std::ofstream(path) << "#!/bin/sh\n" << body << "\n";
  ::chmod(path.c_str(), 0755);
  return path;
}

/// The SimulationError text of one Step exchange with the worker.
std::string call_error(WorkerProcess& w, double timeout_s = -1.0) {
  try {
    w.call(protocol::encode(protocol::StepRequest{}), "step 7", timeout_s);
  } catch (const gin::SimulationError& e) {
    return e.what();
  }
  return "";
}

TEST(WorkerProcess, GarbageReplyIsAMalformedReplyAndTheWorkerIsKilled) {
  WorkerLaunch l;
  l.program = script("garbage",
                     "head -c 28 <&3 >/dev/null; printf 'this is no message at all' >&4; sleep 30");
  WorkerProcess w(l);
  const pid_t pid = w.pid();
  const std::string err = call_error(w);
  EXPECT_NE(err.find("lost during step 7: malformed reply (not a gin worker message"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("; killed"), std::string::npos) << err;
  EXPECT_FALSE(w.alive());
  EXPECT_NE(::kill(pid, 0), 0);  // reaped: no such process
}

TEST(WorkerProcess, ExitIsReportedWithStatusAndLastOutput) {
  WorkerLaunch l;
  l.program =
      script("exit", "echo 'Warning: first line'; echo 'Error: the last words' >&2; exit 3");
  WorkerProcess w(l);
  const std::string err = call_error(w);
  EXPECT_NE(err.find("it exited with status 3"), std::string::npos) << err;
  EXPECT_NE(err.find("its last output: Warning: first line | Error: the last words"),
            std::string::npos)
      << err;
}

TEST(WorkerProcess, SignalIsNamed) {
  WorkerLaunch l;
  l.program = script("abort", "kill -ABRT $$");
  WorkerProcess w(l);
  const std::string err = call_error(w);
  EXPECT_NE(err.find("it died by signal 6 (SIGABRT"), std::string::npos) << err;
}

TEST(WorkerProcess, HangPastTheTimeoutIsKilled) {
  WorkerLaunch l;
  l.program = script("hang", "sleep 30");
  WorkerProcess w(l);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string err = call_error(w, 0.3);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(err.find("no reply within 0.3 s (hung); killed"), std::string::npos) << err;
  EXPECT_GE(s, 0.3);
  EXPECT_LT(s, 5.0);
}

TEST(WorkerProcess, ProgramThatCannotBeExecutedIsStatus127) {
  WorkerLaunch l;
  l.program = ::testing::TempDir() + "no_such_gin_worker";
  WorkerProcess w(l);
  const std::string err = call_error(w);
  EXPECT_NE(err.find("exited with status 127"), std::string::npos) << err;
  EXPECT_NE(err.find("cannot execute the simulator program"), std::string::npos) << err;
}

TEST(WorkerProcess, OutputGoesToTheLogFileWithTheLoss) {
  WorkerLaunch l;
  l.program = script("log", "echo 'SUMO says hello' >&2; exit 4");
  l.log_file = ::testing::TempDir() + "gin_fake_worker_" + std::to_string(::getpid()) + ".log";
  std::remove(l.log_file.c_str());
  {
    WorkerProcess w(l);
    call_error(w);
  }
  std::ifstream in(l.log_file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("[gin] simulator process "), std::string::npos) << text;
  EXPECT_NE(text.find("SUMO says hello\n[gin] simulator process"), std::string::npos) << text;
  EXPECT_NE(text.find("it exited with status 4"), std::string::npos) << text;
}

TEST(WorkerProcess, AWellFormedReplyIsReturnedAndSigpipeDoesNotKillUs) {
  // Echoes the 28-byte Step request's header type back as an Ack: reads the request, writes a
  // prepared Ack, then exits; the second call writes into a dead pipe (EPIPE, not SIGPIPE).
  const std::string ack = protocol::encode(protocol::AckReply{});
  const std::string ack_file = ::testing::TempDir() + "gin_ack_" + std::to_string(::getpid());
  std::ofstream(ack_file, std::ios::binary) << ack;
  WorkerLaunch l;
  l.program = script("ack", "head -c 28 <&3 >/dev/null; cat '" + ack_file + "' >&4; exit 0");
  WorkerProcess w(l);
  const protocol::Message m = w.call(protocol::encode(protocol::StepRequest{}), "step 1");
  EXPECT_EQ(m.type, protocol::MessageType::kAck);
  const std::string err = call_error(w);
  EXPECT_NE(err.find("exited with status 0"), std::string::npos) << err;
}

}  // namespace
