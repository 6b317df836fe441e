#include "gin/options/compositions.h"

#include <cstddef>
#include <string>
#include <vector>

namespace gin {
namespace {

/// The encoders of `algo`'s rows ("none"; "social, vgru, random_noise, hmm"), joined by `last`
/// before the final one (", " or " or ").
std::string encoders_of(AlgoKind algo, const char* last) {
  std::vector<const char*> names;
  for (const Composition& c : kCompositions)
    if (c.algo == algo) names.push_back(config::name_of(c.encoder));
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? last : ", ";
    out += names[i];
  }
  return out;
}

}  // namespace

const char* composition_name(AlgoKind algo, EncoderKind encoder) {
  for (const Composition& c : kCompositions)
    if (c.algo == algo && c.encoder == encoder) return c.name;
  return nullptr;
}

bool single_frame_state(AlgoKind algo) { return algo == AlgoKind::sac || algo == AlgoKind::wcsac; }

CompositionProblem composition_problem(AlgoKind algo, EncoderKind encoder) {
  if (composition_name(algo, encoder) != nullptr) return {};
  const std::string algo_name = config::name_of(algo);
  const std::string encoder_name = config::name_of(encoder);
  CompositionProblem p;
  if (single_frame_state(algo)) {
    const std::string instead = std::string("; for a social context use algo.name gin") +
                                (algo == AlgoKind::sac ? " with algo.cost_constraint false" : "");
    p.encoder_message = "'" + encoder_name + "' is not allowed with algo.name " + algo_name +
                        " (the single-frame state): allowed: " + encoders_of(algo, ", ") + instead;
    p.algo_message = "'" + algo_name + "' is not allowed with model.encoder " + encoder_name +
                     ": the single-frame state needs model.encoder " + encoders_of(algo, " or ") +
                     instead;
  } else {
    p.encoder_message = "'" + encoder_name + "' is not allowed with algo.name " + algo_name +
                        ": allowed: " + encoders_of(algo, ", ") +
                        "; for the single-frame state use algo.name sac or wcsac";
    p.algo_message = "'" + algo_name + "' is not allowed with model.encoder " + encoder_name +
                     ": " + algo_name + " needs a social context (model.encoder " +
                     encoders_of(algo, " or ") +
                     "); for the single-frame state use algo.name sac or wcsac";
  }
  return p;
}

}  // namespace gin
