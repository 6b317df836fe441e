#pragma once
/// Pieces shared by `gin pretrain` and `gin predict-eval`.
#include <string>

#include "algos/predictor_training.h"

namespace gin::experiments {

/// The files of a `gin pretrain` run directory (besides config.yaml and log.txt).
struct PretrainFiles {
  static constexpr const char* kBest = "checkpoints/predictor_best.pt";  ///< best validation ADE
  static constexpr const char* kLast = "checkpoints/predictor_last.pt";  ///< last epoch
  static constexpr const char* kCurve = "pretrain.csv";                  ///< one row per epoch
  static constexpr const char* kHmm = "checkpoints/hmm.txt";             ///< model.encoder hmm
  static constexpr const char* kHmmCurve = "hmm_fit.csv";    ///< log likelihood per iteration
  static constexpr const char* kEval = "predict_eval.json";  ///< test-file errors
};

/// Prints the ADE/FDE table (model and constant velocity) and the per-step curve of predictor
/// `label` on the demonstration file `data` (frames `dt` s apart), and writes them to the JSON
/// file `out`: {"predictor", "data", "samples", "valid_node_steps", "dt", "model": {"ade",
/// "fde", "curve": [...]}, "constant_velocity": {...}}.
void report_prediction_evaluation(const std::string& label, const std::string& data,
                                  const algos::PredictionEvaluation& e, double dt,
                                  const std::string& out);

}  // namespace gin::experiments
