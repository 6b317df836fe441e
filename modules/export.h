#pragma once
/// TorchScript export of a trained policy and predictor for deployment (gin-drive, Python).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "modules/actor_critic.h"
#include "modules/decoder.h"
#include "modules/encoders.h"
#include "modules/heads.h"

namespace gin::modules {

/// Input sizes the exported graphs are traced with (batch 1; the shapes are fixed).
struct ExportSizes {
  int64_t channels = 10;      ///< C: node channels
  int64_t history = 24;       ///< H
  int64_t nodes = 10;         ///< N
  int64_t hops = 2;           ///< L: adjacency holds L+1 matrices
  int64_t path_features = 5;  ///< F_k size
  int64_t horizon = 24;       ///< T_f: predicted frames
};

/// What the export wrote and how well the saved files reproduce the native modules.
struct ExportReport {
  std::string policy_path;     ///< <dir>/policy.pt
  std::string predictor_path;  ///< <dir>/predictor.pt ("" without a decoder)
  std::string spec_path;       ///< <dir>/spec.json
  /// max |a_jit - a_native| over the check inputs, after reloading policy.pt from disk.
  double policy_max_abs_diff = 0.0;
  /// Same for predictor.pt's positions (0 without a decoder).
  double predictor_max_abs_diff = 0.0;
};

/// A traceable function of the export's inputs (in the order each model's doc gives).
using ExportFn = std::function<torch::Tensor(const std::vector<torch::Tensor>&)>;

/// What an export traces, as functions of the exported inputs, and the modules they read.
/// Any composition of modules can be exported this way (algos' WCSAC builds one for each of its
/// policies: experiments/export_checkpoint.h); the overloads below build one for a context
/// encoder with a DAP or max-pool head.
struct ExportedModel {
  /// (nodes [1, C, H, N], adjacency [1, L+1, N, N], positions [1, N, 2], mask [1, H, N],
  /// path_features [1, F_k]) -> deterministic action [1, A].
  ExportFn policy;
  /// (nodes, adjacency, mask, last_displacement [1, N, 2], positions) -> predicted positions
  /// [1, N, T_f, 2]; empty: no predictor.pt.
  ExportFn predictor;
  /// Every module the functions read: in eval mode and with parameters that do not require a
  /// gradient while the export runs (the tracer stores them as constants), restored afterwards.
  std::vector<torch::nn::Module*> modules;
  std::string encoder_kind;  ///< spec.json "encoder" (social, vgru, single_frame, ...)
  std::string head_kind;     ///< spec.json "head" (dap, maxpool)
  int64_t action_dim = 2;
};

/// The exported predictor: encoder's hidden state -> decoder rollout of `horizon` frames, as a
/// function of (nodes, adjacency, mask, last_displacement, positions) (ExportedModel::predictor).
ExportFn predictor_function(ContextEncoder encoder, TrajectoryDecoder decoder, int64_t horizon);

/// The per-node mask the exported heads read: the last frame of a per-frame mask, [B, H, N] ->
/// [B, N]. For an acting window (reference = the last frame) it is SocialGraph::valid, what the
/// agent's head reads; it also equals node_mask() there, since slots are filled from that frame.
torch::Tensor head_mask(const torch::Tensor& mask);

/// Traces `model` and writes into `dir` (created if missing):
///  - policy.pt: forward(nodes [1, C, H, N], adjacency [1, L+1, N, N], positions [1, N, 2],
///    mask [1, H, N], path_features [1, F_k]) -> deterministic action [1, A] = tanh(mean);
///  - predictor.pt (when decoder is given): forward(nodes, adjacency, mask [1, H, N],
///    last_displacement [1, N, 2], positions [1, N, 2]) -> predicted positions [1, N, T_f, 2];
///  - spec.json: names, shapes, dtypes (float32) and units of every input and output.
/// The inputs are those the agent computes from (algos/wcsac.h): mask is the per-frame mask of
/// the social graph (SocialGraph::mask, frame H-1 = the reference frame), which an encoder reads
/// as it is, and the head reads its last frame, the graph's `valid`; H is sizes.history (1 for
/// the single-frame state of SAC and WCSAC). Both files carry the int attributes
/// gin::kExportFormatAttribute = gin::kExportFormatVersion and gin::kExportHistoryAttribute = H
/// (gin/export_format.h). Each file is reloaded with torch::jit::load and compared with the same
/// functions run natively (outside the tracer, so on the accelerated kernels where they apply) on
/// `checks` random inputs drawn from `seed` (nodes entering mid-window among them). Throws
/// gin::Error on I/O failure; it does not judge the differences.
ExportReport export_torchscript(const std::string& dir, const ExportedModel& model,
                                const ExportSizes& sizes, uint64_t seed = 0, int checks = 4);

/// A context encoder with the fusion + DAP head (the GIN policy): Z of `encoder` -> head ->
/// actor. `decoder` may be empty (TrajectoryDecoder{nullptr}): then no predictor.pt is written.
/// Throws gin::Error if the encoder kind cannot be exported (random_noise).
ExportReport export_torchscript(const std::string& dir, ContextEncoder encoder, FusionDapHead head,
                                SquashedGaussianActor actor, TrajectoryDecoder decoder,
                                const ExportSizes& sizes, uint64_t seed = 0, int checks = 4);

/// The same with max pooling of Z (model.head = maxpool, the "no DAP" ablation): the head reads
/// Z [1, N, Dz] and the last frame of the mask; policy.pt keeps the same five inputs (positions
/// unused).
ExportReport export_torchscript(const std::string& dir, ContextEncoder encoder, MaxPoolHead head,
                                SquashedGaussianActor actor, TrajectoryDecoder decoder,
                                const ExportSizes& sizes, uint64_t seed = 0, int checks = 4);

}  // namespace gin::modules
