#include "gin/error.h"

namespace gin::detail {

void throw_check_failure(const char* file, int line, const std::string& expr,
                         const std::string& detail) {
  std::string path(file);
  // Keep the path relative to the source tree: "gin/error.cpp", not the build machine's root.
  for (const char* root : {"/gin/", "/modules/", "/envs/", "/algos/", "/experiments/", "/tests/"}) {
    const auto pos = path.rfind(root);
    if (pos != std::string::npos) {
      path = path.substr(pos + 1);
      break;
    }
  }
  std::string what = path + ":" + std::to_string(line) + ": check failed: " + expr;
  if (!detail.empty()) what += " (" + detail + ")";
  throw Error(what);
}

}  // namespace gin::detail
