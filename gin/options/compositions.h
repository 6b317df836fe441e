#pragma once
/// The compositions that algo.name and model.encoder make (algos/wcsac.h builds them), in one
/// table: the configuration reader refuses every pair the table does not have, and the agent
/// takes its name from it.
#include <array>
#include <string>

#include "gin/options/algo.h"
#include "gin/options/model.h"

namespace gin {

struct Composition {
  AlgoKind algo;
  EncoderKind encoder;
  const char* name;  ///< what checkpoints record: sac, wcsac, gin, gin-hmm
};

inline constexpr std::array<Composition, 6> kCompositions{{
    {AlgoKind::sac, EncoderKind::none, "sac"},
    {AlgoKind::wcsac, EncoderKind::none, "wcsac"},
    {AlgoKind::gin, EncoderKind::social, "gin"},
    {AlgoKind::gin, EncoderKind::vgru, "gin"},
    {AlgoKind::gin, EncoderKind::random_noise, "gin"},
    {AlgoKind::gin, EncoderKind::hmm, "gin-hmm"},
}};

/// The composition's name, or nullptr for a pair the table does not have.
const char* composition_name(AlgoKind algo, EncoderKind encoder);
/// The state the algorithm reads: the single frame (sac, wcsac: model.encoder none) or a
/// context over H frames (gin).
bool single_frame_state(AlgoKind algo);

/// Why the pair is refused, as the message reported against model.encoder ("'social' is not
/// allowed with algo.name sac (the single-frame state): allowed: none; ...") and against
/// algo.name; both empty for a pair of the table.
struct CompositionProblem {
  std::string encoder_message;
  std::string algo_message;
};
CompositionProblem composition_problem(AlgoKind algo, EncoderKind encoder);

}  // namespace gin
