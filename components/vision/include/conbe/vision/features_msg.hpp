#pragma once
// The adapter from the vision library's plain struct to the features/{head,hand} message.

#include "conbe/vision/frame_features.hpp"

#include <Features.h>

namespace conbe::vision {

/// Fills every field of `msg` but `msg.frame` and `msg.camera`.
void to_msg(const FrameFeatures& features, conbe_msgs::msg::Features& msg);

}  // namespace conbe::vision
