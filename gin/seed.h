#pragma once
/// Seeding: one root seed, sub-seeds derived per component by name.
///
/// derive_seed(root, "component") = splitmix64(root XOR fnv1a64("component")). It never reads
/// the clock; the same root and name always give the same sub-seed, and different names give
/// statistically independent ones. Components in use: "sumo", "env", "torch", "replay",
/// "explore", "eval"; an evaluation episode k uses derive_seed(derive_seed(root, "eval"), k).
#include <cstdint>
#include <string_view>

namespace gin {

/// SplitMix64 finaliser: a bijective 64-bit mix.
std::uint64_t splitmix64(std::uint64_t x);
/// FNV-1a 64-bit hash of a name.
std::uint64_t fnv1a64(std::string_view name);
/// Sub-seed of a named component.
std::uint64_t derive_seed(std::uint64_t root, std::string_view component);
/// Sub-seed of the k-th item (episode, process) of a component.
std::uint64_t derive_seed(std::uint64_t root, std::uint64_t index);

}  // namespace gin
