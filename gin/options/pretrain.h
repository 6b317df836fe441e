#pragma once
/// Options of the `pretrain` section: offline predictor training on rule-driver demonstrations
/// (`gin pretrain`; the GRIP and V-GRU baselines of Table II, the HMM encoder of Table III).
#include <string>
#include <vector>

#include "gin/config_rules.h"

namespace gin {

struct PretrainOptions {
  std::string train_data;            ///< demonstration file (gin collect) to train on
  std::string test_data;             ///< demonstration file evaluated at the end ("" = none)
  bool successes_only = true;        ///< train on successful (accident-free) episodes only
  double validation_fraction = 0.1;  ///< share of the training episodes held out for validation
  int epochs = 30;                   ///< most epochs
  int patience = 5;                  ///< early stop after this many epochs without a better ADE
  int batch_size = 64;               ///< samples per step
  long max_batches_per_epoch = 0;    ///< 0 = every training sample each epoch
  double lr = 1e-3;                  ///< Adam learning rate
  int stride = 1;                    ///< take every stride-th frame as a reference
  int hmm_iterations = 100;          ///< most Baum-Welch iterations (model.encoder hmm)
  double hmm_tolerance = 1e-4;       ///< stop when the mean log likelihood per frame gains less

  template <class V>
  void visit(V& v) {
    v("train_data", train_data, "demonstration file to train on (written by gin collect)");
    v("test_data", test_data, "demonstration file evaluated after training, empty = none");
    v("successes_only", successes_only, "train on successful (accident-free) episodes only");
    v("validation_fraction", validation_fraction, "share of training episodes for validation",
      config::open(0.0, 1.0));
    v("epochs", epochs, "most epochs", config::closed(1, 100000));
    v("patience", patience, "epochs without a better validation ADE before stopping",
      config::closed(1, 100000));
    v("batch_size", batch_size, "samples per step", config::closed(1, 100000));
    v("max_batches_per_epoch", max_batches_per_epoch, "0 = the whole training set per epoch",
      config::non_negative());
    v("lr", lr, "Adam learning rate", config::positive());
    v("stride", stride, "every stride-th frame is a reference", config::closed(1, 100000));
    v("hmm_iterations", hmm_iterations, "most Baum-Welch iterations", config::closed(1, 100000));
    v("hmm_tolerance", hmm_tolerance,
      "Baum-Welch stops when the log likelihood per frame gains less", config::non_negative());
  }
  std::vector<config::Problem> cross_check() const { return {}; }
};

}  // namespace gin
