#pragma once
/// The run directory (docs/ARCHITECTURE.md, "Run directory") and the small files the runner keeps in it.
#include <string>
#include <vector>

namespace gin::experiments {

/// Paths of one run: config.yaml, log.txt, train.csv, eval.csv, eval.json, checkpoints/,
/// export/.
struct RunDirectory {
  std::string root;

  std::string config() const { return root + "/config.yaml"; }
  std::string log() const { return root + "/log.txt"; }
  std::string train_csv() const { return root + "/train.csv"; }
  std::string eval_csv() const { return root + "/eval.csv"; }
  std::string eval_json() const { return root + "/eval.json"; }
  std::string checkpoints() const { return root + "/checkpoints"; }
  std::string latest_checkpoint() const { return checkpoints() + "/latest"; }
  std::string best_checkpoint() const { return checkpoints() + "/best"; }
  std::string export_dir() const { return root + "/export"; }

  /// Creates a fresh run directory. Throws UsageError when it exists and is not empty
  /// ("use --resume to continue it, or another --run-dir").
  static RunDirectory create(const std::string& root);
  /// Opens an existing run for --resume; throws when it has no config.yaml.
  static RunDirectory open(const std::string& root);
  /// Resolves RUN_OR_CHECKPOINT: a run directory (uses checkpoints/best, else latest) or a
  /// checkpoint folder inside one. Returns the run and the checkpoint folder.
  static RunDirectory from_run_or_checkpoint(const std::string& path, std::string* checkpoint);
};

/// Appends rows to a CSV file with a fixed header; every row is flushed at once so that a crash
/// loses nothing that was reported.
class CsvLog {
 public:
  CsvLog() = default;
  /// Opens `path` for appending; writes the header when the file is new or empty; throws when
  /// an existing header differs.
  CsvLog(const std::string& path, std::vector<std::string> columns);
  void append(const std::vector<std::string>& values);
  const std::string& path() const { return path_; }
  std::size_t columns() const { return columns_.size(); }

 private:
  std::string path_;
  std::vector<std::string> columns_;
};

/// Keeps the header and the first `rows` data rows of a CSV file (used on --resume so that rows
/// written after the checkpoint are neither duplicated nor left as a gap).
void truncate_csv_rows(const std::string& path, std::size_t rows);
/// Number of data rows (lines after the header).
std::size_t count_csv_rows(const std::string& path);
/// Reads a CSV file: header and rows of cells (no quoting: the runner never writes commas).
std::vector<std::vector<std::string>> read_csv(const std::string& path);

/// Formats a double for CSV/JSON with up to 10 significant digits.
std::string num(double v);

}  // namespace gin::experiments
