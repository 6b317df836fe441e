#pragma once
/// The version of the TorchScript export's input format, shared by the exporter
/// (modules/export.h) and the deployment runner (gin-drive), which links neither gin::modules nor
/// gin::algos. Each exported module carries it as an int attribute; spec.json as "version".
#include <cstdint>

namespace gin {

/// 1: mask [1, N] (per node). 2: mask [1, H, N] (per frame, what the trained agent reads).
/// 3: the node motion channels relative to the ego (other minus ego, gin/features/social_graph.h)
/// and path_features [1, F] with F = 5 (F_k) or 10 (F_k and the leader block), F in the
/// attribute kExportPathFeaturesAttribute.
constexpr std::int64_t kExportFormatVersion = 3;
/// Name of the attribute of policy.pt and predictor.pt that holds kExportFormatVersion (files of
/// version 1 have none).
constexpr const char* kExportFormatAttribute = "gin_export_format";
/// Name of the int attribute of policy.pt and predictor.pt that holds H, the frames of the state
/// window they were traced with (1 for the single-frame state of SAC and WCSAC). Files written
/// before it existed have none: their H is the configuration's features.history.
constexpr const char* kExportHistoryAttribute = "gin_history";

/// Name of the int attribute of policy.pt and predictor.pt that holds F, the path features the
/// policy reads (the first F of an observation's path features).
constexpr const char* kExportPathFeaturesAttribute = "gin_path_features";

}  // namespace gin
