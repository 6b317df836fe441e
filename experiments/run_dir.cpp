#include "experiments/run_dir.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gin/error.h"
#include "gin/io/atomic_file.h"

namespace gin::experiments {
namespace fs = std::filesystem;

RunDirectory RunDirectory::create(const std::string& root) {
  std::error_code ec;
  if (fs::exists(root) && !fs::is_empty(root, ec))
    throw UsageError(
        "run directory '" + root +
        "' exists and is not empty: use --resume to continue it, or another --run-dir");
  fs::create_directories(fs::path(root) / "checkpoints", ec);
  if (ec) throw Error(root + ": cannot create run directory: " + ec.message());
  return RunDirectory{root};
}

RunDirectory RunDirectory::open(const std::string& root) {
  RunDirectory run{root};
  if (!fs::exists(run.config()))
    throw UsageError("'" + root + "' is not a run directory (no config.yaml)");
  fs::create_directories(run.checkpoints());
  return run;
}

RunDirectory RunDirectory::from_run_or_checkpoint(const std::string& path,
                                                  std::string* checkpoint) {
  const fs::path p(path);
  if (!fs::exists(p))
    throw UsageError("'" + path + "' does not exist (expected a run directory or a checkpoint)");
  if (fs::exists(p / "config.yaml")) {
    RunDirectory run{path};
    if (checkpoint) {
      if (fs::exists(run.best_checkpoint()))
        *checkpoint = run.best_checkpoint();
      else if (fs::exists(run.latest_checkpoint()))
        *checkpoint = run.latest_checkpoint();
      else
        throw CheckpointError("run '" + path +
                              "' has no checkpoint (checkpoints/best or checkpoints/latest)");
    }
    return run;
  }
  // A checkpoint folder: RUN/checkpoints/NAME
  const fs::path run_root = p.parent_path().parent_path();
  if (p.parent_path().filename() == "checkpoints" && fs::exists(run_root / "config.yaml")) {
    if (checkpoint) *checkpoint = path;
    return RunDirectory{run_root.string()};
  }
  throw UsageError("'" + path +
                   "' is neither a run directory (with config.yaml) nor a checkpoint inside one");
}

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + v[i];
  return s;
}
}  // namespace

CsvLog::CsvLog(const std::string& path, std::vector<std::string> columns)
    : path_(path), columns_(std::move(columns)) {
  std::string first;
  {
    std::ifstream in(path_);
    if (in) std::getline(in, first);
  }
  if (first.empty()) {
    std::ofstream out(path_, std::ios::trunc);
    if (!(out << join(columns_) << "\n")) throw Error(path_ + ": cannot write CSV header");
  } else if (first != join(columns_)) {
    throw Error(path_ + ": existing header '" + first + "' differs from '" + join(columns_) + "'");
  }
}

void CsvLog::append(const std::vector<std::string>& values) {
  GIN_CHECK_EQ(values.size(), columns_.size());
  std::ofstream out(path_, std::ios::app);
  out << join(values) << "\n";
  out.flush();
  if (!out) throw Error(path_ + ": cannot append a row (disk full?)");
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DataError(path + ": cannot open CSV file");
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) rows.push_back(split(line));
  return rows;
}

std::size_t count_csv_rows(const std::string& path) {
  if (!fs::exists(path)) return 0;
  const auto rows = read_csv(path);
  return rows.empty() ? 0 : rows.size() - 1;
}

void truncate_csv_rows(const std::string& path, std::size_t rows) {
  if (!fs::exists(path)) return;
  std::ifstream in(path);
  std::string text, line;
  std::size_t kept = 0;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (header) {
      text += line + "\n";
      header = false;
      continue;
    }
    if (kept == rows) break;
    text += line + "\n";
    ++kept;
  }
  in.close();
  io::write_file_atomic(path, text);
}

std::string num(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace gin::experiments
