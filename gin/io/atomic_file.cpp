#include "gin/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gin/error.h"
#include "gin/fault.h"

namespace gin::io {
namespace {

std::string errno_text() { return std::strerror(errno); }

void fsync_path(const std::string& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) return;  // best effort: some file systems do not allow opening folders
  const int rc = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  errno = saved;
  if (rc != 0 && !directory) throw Error(path + ": fsync failed: " + errno_text());
}

}  // namespace

void sync_file(const std::string& path) { fsync_path(path, false); }

void sync_directory(const std::string& dir) { fsync_path(dir.empty() ? "." : dir, true); }

void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& writer) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const fs::path temp =
      dir / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()));
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(temp.string() + ": cannot create temporary file: " + errno_text());
    writer(out);
    out.flush();
    if (!out) {
      const std::string why = errno_text();
      out.close();
      std::error_code ec;
      fs::remove(temp, ec);
      throw Error(path + ": write failed (" + why + "); the previous file is kept");
    }
  }
  try {
    fsync_path(temp.string(), false);
  } catch (...) {
    std::error_code ec;
    fs::remove(temp, ec);
    throw;
  }
  fault::point("atomic_file.unrenamed");  // temp complete and durable, target still the old one
  if (std::rename(temp.c_str(), target.c_str()) != 0) {
    const std::string why = errno_text();
    std::error_code ec;
    fs::remove(temp, ec);
    throw Error(path + ": cannot replace file: " + why);
  }
  sync_directory(dir.string());
}

void write_file_atomic(const std::string& path, const std::string& content) {
  write_file_atomic(path, [&](std::ostream& out) {
    // In two halves with a fault point between: a kill there leaves a torn temp file.
    const std::size_t half = content.size() / 2;
    out.write(content.data(), static_cast<std::streamsize>(half));
    out.flush();
    fault::point("atomic_file.partial");
    out.write(content.data() + half, static_cast<std::streamsize>(content.size() - half));
  });
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open file (missing or unreadable)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace gin::io
