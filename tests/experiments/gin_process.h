#pragma once
// Runs the built `gin` executable from tests (GIN_EXECUTABLE is set by CMake), and the files
// and folders those tests share.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace gin_test {

/// The tiny configuration of the end-to-end tests (tests/data/tiny_gin.yaml).
inline const std::string kTiny = std::string(GIN_TEST_DATA_DIR) + "/tiny_gin.yaml";

/// A path in the test temp folder that does not exist (removed if it did): "gin_" + name + the
/// process id, so that tests running at the same time do not share it.
inline std::string fresh_path(const std::string& name) {
  const std::string path = ::testing::TempDir() + "gin_" + name + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(path);
  return path;
}

/// fresh_path(name), created as an empty folder.
inline std::string fresh_dir(const std::string& name) {
  const std::string dir = fresh_path(name);
  std::filesystem::create_directories(dir);
  return dir;
}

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
