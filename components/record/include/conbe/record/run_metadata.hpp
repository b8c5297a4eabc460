#pragma once
// The Metadata records of a recording: what ran (the launch file and every component's parameter
// file it names, with their overrides), where (host) and which build (version and commit).

#include "conbe/mcap/records.hpp"

#include <string>
#include <vector>

namespace conbe::record {

/// "launch": {file, text}; "parameters": {component: parameter file text, with its overrides};
/// nothing for an empty `launch_file`. Throws std::runtime_error when the file cannot be read.
[[nodiscard]] std::vector<mcap::Metadata> launch_metadata(const std::string& launch_file);

/// "conbe": {host, version, started_ns, recorder}.
[[nodiscard]] mcap::Metadata run_metadata(const std::string& version, uint64_t started_ns);

}  // namespace conbe::record
