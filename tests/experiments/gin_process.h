#pragma once
// Runs the built `gin` executable from tests (GIN_EXECUTABLE is set by CMake).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace gin_test {

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr together
};

/// Runs a command line through the shell, stderr into stdout. code: the exit code, or 128 +
/// the signal that ended the process (as a shell reports it).
inline Result run_command(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

/// Runs `[env] gin args`. env: NAME=VALUE assignments for this run only.
inline Result run_gin(const std::string& args, const std::string& env = "") {
  return run_command((env.empty() ? "" : env + " ") + std::string(GIN_EXECUTABLE) + " " + args);
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace gin_test
