// `gin pretrain CONFIG [--set k=v]... [--run-dir DIR]`: offline training of the predictor
// (model.encoder social = GRIP with features.wedge false, vgru = V-GRU) on rule-driver
// demonstrations with validation, early stopping on ADE and a checkpoint of the best epoch; or,
// with model.encoder hmm, a Baum-Welch fit of the Gaussian HMM encoder.
#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numeric>
#include <random>

#include "algos/demonstrations.h"
#include "algos/hmm.h"
#include "algos/predictor_training.h"
#include "experiments/cli.h"
#include "experiments/commands/commands.h"
#include "experiments/commands/prediction.h"
#include "experiments/run_dir.h"
#include "gin/config.h"
#include "gin/error.h"
#include "gin/io/atomic_file.h"
#include "gin/seed.h"

namespace gin::experiments {
namespace {

struct PretrainArgs {
  ConfigArgs config;
  std::string run_dir;
};

/// Training and validation episode indices: the selected episodes shuffled with the seed, the
/// last validation_fraction of them (at least one) held out.
std::pair<std::vector<int>, std::vector<int>> split_episodes(const algos::DemonstrationSet& set,
                                                             const PretrainOptions& o,
                                                             std::uint64_t seed) {
  std::vector<int> episodes = algos::select_episodes(set, o.successes_only);
  if (episodes.size() < 2)
    throw DataError(o.train_data + ": " + std::to_string(episodes.size()) +
                    " usable episode(s); pretraining needs at least 2 (one for validation)");
  std::mt19937_64 rng(derive_seed(seed, "pretrain-split"));
  std::shuffle(episodes.begin(), episodes.end(), rng);
  const std::size_t held = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::lround(o.validation_fraction * episodes.size())), 1,
      episodes.size() - 1);
  std::vector<int> validation(episodes.end() - held, episodes.end());
  episodes.resize(episodes.size() - held);
  return {episodes, validation};
}

void pretrain_hmm(const Config& config, const RunDirectory& run,
                  std::shared_ptr<const algos::DemonstrationSet> set,
                  const std::vector<int>& episodes) {
  // Accident-free samples: successful episodes only when pretrain.successes_only (the
  // default), else every episode without a collision.
  std::vector<int> used;
  for (int e : episodes)
    if (!set->episodes[e].collision) used.push_back(e);
  // Non-overlapping history windows (stride H unless a larger stride is set).
  const int stride = std::max(config.pretrain.stride, config.features.history);
  algos::PredictionDataset data(set, config.features, used, stride);
  std::vector<Eigen::MatrixXd> sequences;
  constexpr int kChunk = 256;
  for (std::size_t from = 0; from < data.size(); from += kChunk) {
    std::vector<std::size_t> idx(std::min<std::size_t>(kChunk, data.size() - from));
    std::iota(idx.begin(), idx.end(), from);
    auto s = algos::hmm_sequences(data.batch(idx));
    for (auto& m : s) sequences.push_back(std::move(m));
  }
  algos::GaussianHmmOptions o;
  o.states = config.model.hmm_states;
  o.max_iterations = config.pretrain.hmm_iterations;
  o.tolerance = config.pretrain.hmm_tolerance;
  o.seed = derive_seed(config.seed, "hmm");
  algos::GaussianHmm hmm(o.states, algos::kHmmObservationDim);
  spdlog::info("fitting a {}-state Gaussian HMM on {} node sequences from {} episodes", o.states,
               sequences.size(), used.size());
  const auto fit = hmm.fit(sequences, o);
  CsvLog curve(run.root + "/" + PretrainFiles::kHmmCurve,
               {"iteration", "log_likelihood", "log_likelihood_per_frame"});
  for (std::size_t i = 0; i < fit.log_likelihood.size(); ++i)
    curve.append({std::to_string(i), num(fit.log_likelihood[i]),
                  num(fit.log_likelihood[i] / static_cast<double>(fit.frames))});
  io::write_file_atomic(run.root + "/" + PretrainFiles::kHmm, hmm.to_text());
  std::printf(
      "hmm: states=%d frames=%ld iterations=%d converged=%d log_likelihood_per_frame=%.6f\n",
      o.states, fit.frames, fit.iterations, fit.converged ? 1 : 0,
      fit.log_likelihood.back() / static_cast<double>(fit.frames));
  for (int s = 0; s < o.states; ++s)
    std::printf("state %d: pi=%.3f stay=%.3f mean x=%.2f y=%.2f vx=%.2f vy=%.2f\n", s,
                hmm.initial()(s), hmm.transition()(s, s), hmm.means()(s, 0), hmm.means()(s, 1),
                hmm.means()(s, 2), hmm.means()(s, 3));
  std::cout << "wrote " << run.root << "/" << PretrainFiles::kHmm << "\n";
}

int run_pretrain(const PretrainArgs& a) {
  const Config config = load_config(a.config.path, a.config.overrides);
  const PretrainOptions& p = config.pretrain;
  if (p.train_data.empty())
    throw ConfigError(a.config.path + ": pretrain.train_data is empty (a file from gin collect)");
  const EncoderKind encoder = config.model.encoder;
  const std::string kind = config::name_of(encoder);
  if (encoder != EncoderKind::social && encoder != EncoderKind::vgru && encoder != EncoderKind::hmm)
    throw ConfigError(a.config.path +
                      ": gin pretrain trains model.encoder social (GRIP), vgru "
                      "(V-GRU) or hmm, got '" +
                      kind + "'");
  const std::string dir = a.run_dir.empty()
                              ? "runs/pretrain-" + config.method_label() + "-" +
                                    std::filesystem::path(a.config.path).stem().string() + "-seed" +
                                    std::to_string(config.seed)
                              : a.run_dir;
  auto set =
      std::make_shared<const algos::DemonstrationSet>(algos::read_demonstrations(p.train_data));
  const RunDirectory run = RunDirectory::create(dir);
  setup_logging(config.log.level, run.log());
  io::write_file_atomic(run.config(), to_yaml(config));
  torch::set_num_threads(config.train.threads);
  torch::manual_seed(derive_seed(config.seed, "torch_global"));
  const auto [train_episodes, val_episodes] = split_episodes(*set, p, config.seed);
  spdlog::info("gin pretrain {} -> {} (encoder {}, {} training / {} validation episodes of {})",
               a.config.path, run.root, kind, train_episodes.size(), val_episodes.size(),
               set->episodes.size());
  if (encoder == EncoderKind::hmm) {
    std::vector<int> all = train_episodes;
    all.insert(all.end(), val_episodes.begin(), val_episodes.end());
    pretrain_hmm(config, run, set, all);
    return 0;
  }
  const algos::PredictionDataset training(set, config.features, train_episodes, p.stride);
  const algos::PredictionDataset validation(set, config.features, val_episodes, p.stride);
  algos::Predictor predictor(config.model, config.features, config.seed);
  algos::PredictorTrainingOptions o;
  o.epochs = p.epochs;
  o.patience = p.patience;
  o.batch_size = p.batch_size;
  o.max_batches_per_epoch = p.max_batches_per_epoch;
  o.lr = p.lr;
  o.teacher_forcing = config.algo.teacher_forcing;
  o.grad_clip = config.algo.grad_clip;
  o.seed = config.seed;
  o.best_checkpoint = run.root + "/" + PretrainFiles::kBest;
  o.last_checkpoint = run.root + "/" + PretrainFiles::kLast;
  spdlog::info("{} training samples, {} validation samples", training.size(), validation.size());
  CsvLog curve(run.root + "/" + PretrainFiles::kCurve,
               {"epoch", "train_loss", "val_ade", "val_fde", "seconds", "best"});
  const auto result =
      algos::train_predictor(predictor, training, validation, o, [&](const algos::EpochRecord& r) {
        curve.append({std::to_string(r.epoch), num(r.train_loss), num(r.val_ade), num(r.val_fde),
                      num(r.seconds), r.best ? "1" : "0"});
        spdlog::info("epoch {} loss {:.4f} val ADE {:.3f} m FDE {:.3f} m ({:.1f} s){}", r.epoch,
                     r.train_loss, r.val_ade, r.val_fde, r.seconds, r.best ? " best" : "");
      });
  std::printf("best epoch %d of %zu: validation ADE %.3f m%s\n", result.best_epoch,
              result.epochs.size(), result.best_val_ade,
              result.early_stopped ? " (early stop)" : "");
  if (!p.test_data.empty()) {
    auto test =
        std::make_shared<const algos::DemonstrationSet>(algos::read_demonstrations(p.test_data));
    const algos::PredictionDataset data(test, config.features, {}, 1);
    const auto e = algos::evaluate_predictor(predictor, data, p.batch_size);
    report_prediction_evaluation(config.method_label(), p.test_data, e, test->dt,
                                 run.root + "/" + PretrainFiles::kEval);
  }
  std::cout << "wrote " << run.root << "/" << PretrainFiles::kBest << "\n";
  return 0;
}

}  // namespace

void add_pretrain_command(CLI::App& app) {
  auto args = std::make_shared<PretrainArgs>();
  auto* cmd =
      app.add_subcommand("pretrain",
                         "offline predictor training on demonstrations: gin pretrain CONFIG "
                         "(pretrain.train_data; model.encoder social = GRIP, vgru = V-GRU, hmm)");
  add_config_args(*cmd, args->config);
  cmd->add_option("--run-dir", args->run_dir,
                  "run directory (default runs/pretrain-METHOD-CONFIG-seedS)");
  cmd->callback([args]() { run_pretrain(*args); });
}

}  // namespace gin::experiments
