#pragma once
/// TorchScript export of a trained policy and predictor for deployment (gin-drive, Python).
#include <cstdint>
#include <string>

#include "modules/actor_critic.h"
#include "modules/decoder.h"
#include "modules/encoders.h"
#include "modules/heads.h"

namespace gin::modules {

/// Input sizes the exported graphs are traced with (batch 1; the shapes are fixed).
struct ExportSizes {
  int64_t channels = 10;       ///< C: node channels
  int64_t history = 24;        ///< H
  int64_t nodes = 10;          ///< N
  int64_t hops = 2;            ///< L: adjacency holds L+1 matrices
  int64_t path_features = 5;   ///< F_k size
  int64_t horizon = 24;        ///< T_f: predicted frames
};

/// What the export wrote and how well the saved files reproduce the native modules.
struct ExportReport {
  std::string policy_path;      ///< <dir>/policy.pt
  std::string predictor_path;   ///< <dir>/predictor.pt ("" without a decoder)
  std::string spec_path;        ///< <dir>/spec.json
  /// max |a_jit - a_native| over the check inputs, after reloading policy.pt from disk.
  double policy_max_abs_diff = 0.0;
  /// Same for predictor.pt's positions (0 without a decoder).
  double predictor_max_abs_diff = 0.0;
};

/// The per-node mask the exported heads read: the last frame of a per-frame mask, [B, H, N] ->
/// [B, N]. For an acting window (reference = the last frame) it is SocialGraph::valid, what the
/// agent's head reads; it also equals node_mask() there, since slots are filled from that frame.
torch::Tensor head_mask(const torch::Tensor& mask);

/// Traces and writes into `dir` (created if missing):
///  - policy.pt: forward(nodes [1, C, H, N], adjacency [1, L+1, N, N], positions [1, N, 2],
///    mask [1, H, N], path_features [1, F_k]) -> deterministic action [1, A] = tanh(mean);
///  - predictor.pt (when decoder is given): forward(nodes, adjacency, mask [1, H, N],
///    last_displacement [1, N, 2], positions [1, N, 2]) -> predicted positions [1, N, T_f, 2];
///  - spec.json: names, shapes, dtypes (float32) and units of every input and output.
/// The inputs are those the GIN agent computes from (algos/gin.cpp): mask is the per-frame mask
/// of the social graph (SocialGraph::mask, frame H-1 = the reference frame), which the encoder
/// reads as it is, and the head reads its last frame, the graph's `valid`. Both files carry the
/// int attribute gin::kExportFormatAttribute = gin::kExportFormatVersion (gin/export_format.h).
/// The modules are evaluated in eval mode without gradients (their train/eval mode is restored
/// afterwards). Each file is reloaded with torch::jit::load and compared with the native
/// modules on `checks` random inputs drawn from `seed` (nodes entering mid-window among them).
/// `decoder` may be empty (TrajectoryDecoder{nullptr}): then no predictor.pt is written. Throws
/// gin::Error if the encoder kind cannot be exported (random_noise), or on I/O failure; it does
/// not judge the differences.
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
