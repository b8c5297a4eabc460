#pragma once
// The parameters of conbe-behavior (bringup/config/behavior.yaml) and their reading into a
// BehaviorModelConfig (library conbe_behavior_config).

#include "conbe/behavior/behavior_model.hpp"
#include "conbe/runtime/parameters.hpp"

namespace conbe::behavior {

/// Declares mode, selection, seed, factor_gain, factor_scaling, join_capacity and the section q_prime.
void declare_behavior_parameters(rt::Parameters& params);

/// Reads loaded parameters; throws rt::ConfigError naming file, line and key.
[[nodiscard]] BehaviorModelConfig behavior_model_config(const rt::Parameters& params);

}  // namespace conbe::behavior
