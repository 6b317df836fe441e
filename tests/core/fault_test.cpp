// The test-fault seam (gin/fault.h). Each case runs in a forked child: the seam reads the
// environment into process-wide state, and a kill must end the child, not the test.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "gin/error.h"
#include "gin/fault.h"

namespace {

/// Exit codes of a child: a check failed; the seam threw gin::Error naming its variable; the
/// seam did not throw where it should have.
constexpr int kChildCheckFailed = 3;
constexpr int kChildThrew = 4;
constexpr int kChildDidNotThrow = 5;
/// How many times a child reaches the point past the one that should kill it.
constexpr int kExtraHits = 3;

struct Child {
  int status = 0;
  std::vector<int> reported;  // what the child wrote to the pipe, in order
};

/// Forks; the child sets the environment (`kill_at`, `trace`: empty = unset), reloads the seam
/// and runs `body(report)`, whose return value is its exit code. `report(i)` sends i to the
/// parent before the child goes on, so the parent knows how far a killed child got.
Child run_child(const std::string& kill_at, const std::string& trace,
                const std::function<int(const std::function<void(int)>&)>& body,
                const std::string& signal_at = "") {
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    const auto set = [](const char* name, const std::string& value) {
      if (value.empty())
        ::unsetenv(name);
      else
        ::setenv(name, value.c_str(), 1);
    };
    set(gin::fault::kKillAtVariable, kill_at);
    set(gin::fault::kTraceVariable, trace);
    set(gin::fault::kSignalAtVariable, signal_at);
    int code = 0;
    try {
      gin::fault::reload_from_environment();
      code = body([&](int i) {
        if (::write(fds[1], &i, sizeof i) != static_cast<ssize_t>(sizeof i))
          ::_exit(kChildCheckFailed);
      });
    } catch (const gin::Error& e) {
      // The message names the variable at fault.
      code = std::string(e.what()).find("GIN_FAULT_") != std::string::npos ? kChildThrew
                                                                           : kChildCheckFailed;
    } catch (...) {
      code = kChildCheckFailed;
    }
    ::_exit(code);
  }
  ::close(fds[1]);
  Child c;
  int value = 0;
  while (::read(fds[0], &value, sizeof value) == static_cast<ssize_t>(sizeof value))
    c.reported.push_back(value);
  ::close(fds[0]);
  ::waitpid(pid, &c.status, 0);
  return c;
}

bool exited_cleanly(const Child& c) { return WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0; }
bool killed(const Child& c) { return WIFSIGNALED(c.status) && WTERMSIG(c.status) == SIGKILL; }

/// Reaches `name` `times` times, reporting the hit number before each.
int hit(const std::function<void(int)>& report, const char* name, int times) {
  for (int i = 1; i <= times; ++i) {
    report(i);
    gin::fault::point(name);
  }
  return 0;
}

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "gin_fault_" + name + "_" + std::to_string(::getpid());
}

}  // namespace

TEST(Fault, UnsetPointsDoNothing) {
  const Child c = run_child("", "", [](const auto& report) {
    hit(report, "checkpoint.begin", 10);
    return gin::fault::kill_point_hits() == 0 ? 0 : kChildCheckFailed;
  });
  EXPECT_TRUE(exited_cleanly(c)) << "status " << c.status;
  EXPECT_EQ(c.reported.size(), 10u);
}

TEST(Fault, KillAtAnotherPointDoesNothing) {
  const Child c = run_child("checkpoint.done:1", "", [](const auto& report) {
    hit(report, "checkpoint.begin", 10);
    hit(report, "checkpoint.done_not", 10);  // a longer name is another point
    return gin::fault::kill_point_hits() == 0 ? 0 : kChildCheckFailed;
  });
  EXPECT_TRUE(exited_cleanly(c)) << "status " << c.status;
  EXPECT_EQ(c.reported.size(), 20u);
}

TEST(Fault, TheNthHitKillsAndNoEarlierOne) {
  for (const int n : {1, 2, 5}) {
    const Child c = run_child("a.point:" + std::to_string(n), "", [n](const auto& report) {
      for (int i = 1; i <= n + kExtraHits; ++i) {
        gin::fault::point("other.point");  // hits of other points do not count
        report(i);
        gin::fault::point("a.point");
        if (gin::fault::kill_point_hits() != i) return kChildCheckFailed;
      }
      return 0;  // survived: the test fails below
    });
    EXPECT_TRUE(killed(c)) << "n=" << n << ": status " << c.status;
    ASSERT_FALSE(c.reported.empty()) << "n=" << n << ": the child died before the first hit";
    EXPECT_EQ(c.reported.back(), n) << "n=" << n << ": died at another hit";
  }
}

TEST(Fault, NameMayContainAColon) {
  const Child c = run_child("a:b:2", "", [](const auto& report) { return hit(report, "a:b", 4); });
  EXPECT_TRUE(killed(c)) << "status " << c.status;
  ASSERT_FALSE(c.reported.empty());
  EXPECT_EQ(c.reported.back(), 2);
}

TEST(Fault, MalformedKillAtIsAnError) {
  for (const char* spec : {"a.point", "a.point:0", "a.point:-1", "a.point:x", "a.point:2x", ":2"}) {
    const Child c = run_child(spec, "", [](const auto&) { return kChildDidNotThrow; });
    EXPECT_TRUE(WIFEXITED(c.status) && WEXITSTATUS(c.status) == kChildThrew)
        << spec << ": status " << c.status;
  }
}

TEST(Fault, TraceListsEveryPointInOrderUpToTheKill) {
  const std::string trace = temp_path("trace");
  std::filesystem::remove(trace);
  const Child c = run_child("b:2", trace, [](const auto& report) {
    report(0);
    for (const char* name : {"a", "b", "a", "b", "a"}) gin::fault::point(name);
    return 0;
  });
  EXPECT_TRUE(killed(c)) << "status " << c.status;
  std::ifstream in(trace);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "a\nb\na\nb\n");  // the killing point is traced before the kill
  std::filesystem::remove(trace);
}

TEST(Fault, UnopenableTraceFileIsAnError) {
  const Child c =
      run_child("", "/nonexistent-dir/trace", [](const auto&) { return kChildDidNotThrow; });
  EXPECT_TRUE(WIFEXITED(c.status) && WEXITSTATUS(c.status) == kChildThrew) << "status " << c.status;
}

TEST(Fault, SignalAtRaisesTheNamedSignalAtTheNthHit) {
  for (const auto& [spec, sig] : std::vector<std::pair<std::string, int>>{
           {"a.point:2:ABRT", SIGABRT}, {"a.point:3:SIGSEGV", SIGSEGV}, {"a.point:1:9", SIGKILL}}) {
    const Child c = run_child(
        "", "", [](const auto& report) { return hit(report, "a.point", 5); }, spec);
    EXPECT_TRUE(WIFSIGNALED(c.status) && WTERMSIG(c.status) == sig)
        << spec << ": status " << c.status;
    ASSERT_FALSE(c.reported.empty()) << spec;
    EXPECT_EQ(c.reported.back(), std::stoi(spec.substr(8, 1))) << spec << ": died at another hit";
  }
}

TEST(Fault, SignalAtIsNotDeferredByAHandlerOrAMask) {
  // A process that handles or blocks the signal still ends by it, as with a real crash.
  const Child c = run_child(
      "", "",
      [](const auto& report) {
        ::signal(SIGABRT, SIG_IGN);
        sigset_t set;
        sigemptyset(&set);
        sigaddset(&set, SIGABRT);
        ::sigprocmask(SIG_BLOCK, &set, nullptr);
        return hit(report, "p", 2);
      },
      "p:1:ABRT");
  EXPECT_TRUE(WIFSIGNALED(c.status) && WTERMSIG(c.status) == SIGABRT) << "status " << c.status;
}

TEST(Fault, MalformedSignalAtIsAnError) {
  for (const char* spec : {"a.point:2", "a.point:0:ABRT", "a.point:x:ABRT", "a.point:2:NOPE",
                           "a.point:2:", ":2:ABRT", "a.point:2:999"}) {
    const Child c = run_child(
        "", "", [](const auto&) { return kChildDidNotThrow; }, spec);
    EXPECT_TRUE(WIFEXITED(c.status) && WEXITSTATUS(c.status) == kChildThrew)
        << spec << ": status " << c.status;
  }
}

TEST(Fault, SignalNames) {
  EXPECT_EQ(gin::fault::signal_from_name("SEGV"), SIGSEGV);
  EXPECT_EQ(gin::fault::signal_from_name("SIGABRT"), SIGABRT);
  EXPECT_EQ(gin::fault::signal_from_name("9"), SIGKILL);
  EXPECT_EQ(gin::fault::signal_from_name("segv"), -1);
  EXPECT_EQ(gin::fault::signal_from_name(""), -1);
}

TEST(Fault, SettingsReadTheirVariableAndRefuseWhatIsNotACount) {
  ::unsetenv("GIN_FAULT_TEST_STEP");
  EXPECT_EQ(gin::fault::setting("TEST_STEP"), -1);
  EXPECT_EQ(gin::fault::text_setting("TEST_STEP"), "");
  ::setenv("GIN_FAULT_TEST_STEP", "30", 1);
  EXPECT_EQ(gin::fault::setting("TEST_STEP"), 30);
  EXPECT_EQ(gin::fault::text_setting("TEST_STEP"), "30");
  for (const char* bad : {"-3", "3x", "x", " 4"}) {
    ::setenv("GIN_FAULT_TEST_STEP", bad, 1);
    try {
      gin::fault::setting("TEST_STEP");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const gin::Error& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("GIN_FAULT_TEST_STEP=") + bad),
                std::string::npos)
          << e.what();
    }
  }
  ::unsetenv("GIN_FAULT_TEST_STEP");
}
