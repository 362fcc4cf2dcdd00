// Internal to report: a stored grasp's keyframes as the results database's keyframes table holds them (a layout
// JSON and one float32 blob), and back.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "results/results_db.hpp"

namespace glab::keyframe_codec {

// Keyframes as one float32 array, frame after frame: t, q_right, q_left, then per body (G, the target, each
// neighbour) its position and quaternion (w x y z). The layout JSON holds the neighbour count and, per phase
// boundary, its frame.
struct EncodedFrames {
  nlohmann::json layout;
  std::vector<float> floats;
};

EncodedFrames encode(const std::vector<StoredFrame>& frames);
// Throws InputError naming `file` when the blob does not match its layout (a damaged database).
std::vector<StoredFrame> decode(const nlohmann::json& layout, const std::string& blob, const std::string& file);

}  // namespace glab::keyframe_codec
