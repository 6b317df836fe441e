#include "envs/env.h"

#include <fstream>

#include "envs/probes.h"
#include "gin/error.h"

namespace gin::envs {

Env::Env(const EnvOptions& options, std::uint64_t root_seed)
    : options_(options), root_seed_(root_seed) {}

Env::~Env() = default;

std::string Env::default_net_file() { return envs::default_net_file(); }

std::string Env::readable_net_file(const EnvOptions& options) {
  const std::string file = !options.net_file.empty()          ? options.net_file
                           : options.probe != ProbeKind::none ? probe_net_file()
                                                              : default_net_file();
  if (!std::ifstream(file).good())
    throw DataError("env.net_file: cannot read the SUMO network '" + file + "'");
  return file;
}

}  // namespace gin::envs
