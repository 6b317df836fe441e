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

/// Prints the ADE/FDE table (model and constant velocity) and the per-step curve.
void print_prediction_evaluation(const std::string& label, const algos::PredictionEvaluation& e,
                                 double dt);

/// JSON: {"samples", "model": {"ade", "fde", "curve": [...]}, "constant_velocity": {...}, ...}.
std::string prediction_evaluation_json(const std::string& label, const std::string& data,
                                       const algos::PredictionEvaluation& e, double dt);

}  // namespace gin::experiments
