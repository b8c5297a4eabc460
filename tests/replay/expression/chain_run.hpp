#pragma once
// Runs conbe-report (the whole chain as real processes, in lockstep) on a synthetic dataset and
// returns its timeline. Datasets and timelines are cached under the build dir and redone when an
// executable or a config is newer, so the tests of this folder share runs; a file lock keeps
// parallel ctest runs from redoing the same one at once.

#include "conbe/report/timeline.hpp"

#include <optional>
#include <string>
#include <vector>

namespace conbe::replay_tests {

/// Whether every executable of the chain is built (else the tests skip).
[[nodiscard]] bool chain_built();

/// The timeline of `condition` (1 or 2) in `mode` ("markov" or "direct"), with conbe-replay's
/// `replay_overrides` (name:=value); nullopt with a message in `error` when the run failed.
[[nodiscard]] std::optional<std::vector<report::TimelineRow>> chain_timeline(
    int condition, const std::string& mode, std::string& error, const std::vector<std::string>& replay_overrides = {});

/// The dataset `name` that `conbe-dataset --out DIR <dataset_args>` writes (cached, redone when the
/// generator or the arguments change); empty with a message in `error` when it failed.
[[nodiscard]] std::string generated_dataset(const std::string& name, const std::vector<std::string>& dataset_args,
                                            std::string& error);

/// The timeline of that dataset (cached like the conditions').
[[nodiscard]] std::optional<std::vector<report::TimelineRow>> dataset_timeline(
    const std::string& name, const std::vector<std::string>& dataset_args, const std::string& mode, std::string& error);

}  // namespace conbe::replay_tests
