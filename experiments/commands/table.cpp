// `gin table RUN_DIR... [--markdown FILE] [--csv FILE]`: mean +- std over runs of each run's
// final evaluation, grouped by method label, in the layout of the paper's Table I. A sweep
// directory (gin sweep) stands for its runs.
#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "experiments/cli.h"
#include "experiments/commands/commands.h"
#include "experiments/run_dir.h"
#include "experiments/sweep_directory.h"
#include "gin/config.h"
#include "gin/error.h"
#include "gin/io/atomic_file.h"
#include "gin/metrics.h"

namespace gin::experiments {
namespace {

const std::vector<std::pair<std::string, std::string>> kColumns = {
    {"return", "Return"},
    {"success_rate", "Success rate"},
    {"distance", "Distance (m)"},
    {"cost", "Cost"},
    {"collision_rate", "Collision rate"},
    {"survival_step", "Survival step"},
    {"success_step", "Success step"}};

/// The final evaluation of a run: metric -> mean over its evaluation episodes.
bool read_run_metrics(const RunDirectory& run, std::map<std::string, double>* out) {
  namespace fs = std::filesystem;
  if (fs::exists(run.eval_json())) {
    YAML::Node root;
    try {
      root = YAML::LoadFile(run.eval_json());
    } catch (const YAML::Exception& e) {
      throw DataError(run.eval_json() + ": not valid JSON: " + e.msg);
    }
    const YAML::Node metrics = root["metrics"] ? root["metrics"] : root;
    for (const auto& [key, label] : kColumns)
      if (metrics[key] && metrics[key]["mean"]) (*out)[key] = metrics[key]["mean"].as<double>();
    return !out->empty();
  }
  if (fs::exists(run.eval_csv())) {
    const auto rows = read_csv(run.eval_csv());
    if (rows.size() < 2) return false;
    const auto& header = rows.front();
    const auto& last = rows.back();
    for (std::size_t i = 0; i < header.size() && i < last.size(); ++i)
      for (const auto& [key, label] : kColumns)
        if (header[i] == key + "_mean") (*out)[key] = std::stod(last[i]);
    return !out->empty();
  }
  return false;
}

struct TableArgs {
  std::vector<std::string> runs;
  std::string markdown;
  std::string csv;
};

void run_table(const TableArgs& a) {
  std::map<std::string, std::map<std::string, std::vector<double>>> by_method;
  std::map<std::string, int> run_count;
  std::vector<std::string> order, missing;
  // A sweep directory stands for its runs; one that has not started is missing.
  std::vector<std::string> runs;
  for (const auto& path : a.runs) {
    if (!std::filesystem::exists(path + "/sweep.yaml")) {
      runs.push_back(path);
      continue;
    }
    const SweepDirectory sweep = SweepDirectory::open(path);
    for (std::size_t i = 0; i < sweep.size(); ++i) {
      if (sweep.progress(i).state != RunState::kNotStarted)
        runs.push_back(sweep.run_dir(i));
      else
        missing.push_back(sweep.run_dir(i) + " (" + sweep.method() + ", seed " +
                          std::to_string(sweep.manifest().seeds[i]) + "): not started");
    }
  }
  for (const auto& path : runs) {
    const RunDirectory run = RunDirectory::open(path);
    const Config config = load_config(run.config());
    const std::string method = config.method_label();
    if (!run_count.count(method)) order.push_back(method);
    run_count[method] += 0;
    std::map<std::string, double> metrics;
    if (!read_run_metrics(run, &metrics)) {
      missing.push_back(path + " (" + method + ", seed " + std::to_string(config.seed) +
                        "): no evaluation (eval.json or eval.csv)");
      continue;
    }
    run_count[method] += 1;
    for (const auto& [k, v] : metrics) by_method[method][k].push_back(v);
  }
  std::string md = "| Method | Runs |";
  std::string sep = "| --- | --- |";
  std::string csv = "method,runs";
  for (const auto& [key, label] : kColumns) {
    md += " " + label + " |";
    sep += " --- |";
    csv += "," + key + "_mean," + key + "_std";
  }
  md += "\n" + sep + "\n";
  csv += "\n";
  char cell[64];
  for (const auto& method : order) {
    md += "| " + method + " | " + std::to_string(run_count[method]) + " |";
    csv += method + "," + std::to_string(run_count[method]);
    for (const auto& [key, label] : kColumns) {
      const auto it = by_method[method].find(key);
      if (it == by_method[method].end() || it->second.empty()) {
        md += " - |";
        csv += ",,";
        continue;
      }
      const MeanStd s = mean_std(it->second);
      // A spread needs two runs: one run's cell is its value alone (and no std in the CSV).
      if (s.count >= 2)
        std::snprintf(cell, sizeof cell, " %.3f ± %.3f |", s.mean, s.std);
      else
        std::snprintf(cell, sizeof cell, " %.3f |", s.mean);
      md += cell;
      csv += "," + num(s.mean) + "," + (s.count >= 2 ? num(s.std) : std::string());
    }
    md += "\n";
    csv += "\n";
  }
  if (!missing.empty()) {
    md += "\nMissing runs:\n";
    for (const auto& m : missing) md += "- " + m + "\n";
  }
  std::cout << md;
  if (!a.markdown.empty()) io::write_file_atomic(a.markdown, md);
  if (!a.csv.empty()) io::write_file_atomic(a.csv, csv);
  for (const auto& m : missing) std::cerr << "gin table: missing " << m << "\n";
}

}  // namespace

void add_table_command(CLI::App& app) {
  auto args = std::make_shared<TableArgs>();
  auto* cmd = app.add_subcommand("table",
                                 "mean +- std over runs, grouped by method (paper Table I layout)");
  cmd->add_option("RUN_DIR", args->runs, "run directories, or sweep directories (their runs)")
      ->required();
  cmd->add_option("--markdown", args->markdown, "also write the markdown table to this file");
  cmd->add_option("--csv", args->csv, "also write the table as CSV to this file");
  cmd->callback([args]() { run_table(*args); });
}

}  // namespace gin::experiments
