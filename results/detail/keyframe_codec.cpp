#include "results/detail/keyframe_codec.hpp"

#include <cstring>

#include "geometry/errors.hpp"

namespace glab::keyframe_codec {
namespace {

constexpr std::size_t kFrameHead = 3, kPoseFloats = 7;

void push_pose(std::vector<float>& f, const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  for (double v : {X.translation().x(), X.translation().y(), X.translation().z(), q.w(), q.x(), q.y(), q.z()})
    f.push_back(static_cast<float>(v));
}
Eigen::Isometry3d read_pose(const float* f) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(f[0], f[1], f[2]);
  X.linear() = Eigen::Quaterniond(f[3], f[4], f[5], f[6]).normalized().toRotationMatrix();
  return X;
}

}  // namespace

EncodedFrames encode(const std::vector<StoredFrame>& frames) {
  EncodedFrames e;
  const std::size_t neighbours = frames.empty() ? 0 : frames[0].X_WN.size();
  e.layout = {{"neighbours", neighbours}, {"events", nlohmann::json::array()}};
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const StoredFrame& k = frames[i];
    GLAB_ASSERT(k.X_WN.size() == neighbours);
    if (!k.event.empty()) e.layout["events"].push_back({i, k.event});
    for (double v : {k.t, k.q_right, k.q_left}) e.floats.push_back(static_cast<float>(v));
    push_pose(e.floats, k.X_WG);
    push_pose(e.floats, k.X_WO);
    for (const Eigen::Isometry3d& X : k.X_WN) push_pose(e.floats, X);
  }
  return e;
}

std::vector<StoredFrame> decode(const nlohmann::json& layout, const std::string& blob, const std::string& file) {
  auto damaged = [&] {
    return InputError(file + ": stored keyframes do not match their layout; rule: a results database gripperlab "
                      "wrote (the file is damaged)");
  };
  if (!layout.is_object() || !layout.contains("neighbours") || !layout["neighbours"].is_number_unsigned() ||
      !layout.contains("events") || !layout["events"].is_array())
    throw damaged();
  const std::size_t neighbours = layout["neighbours"].get<std::size_t>();
  if (neighbours > 10000) throw damaged();
  const std::size_t per_frame = kFrameHead + kPoseFloats * (2 + neighbours);
  if (blob.size() % (per_frame * sizeof(float)) != 0) throw damaged();
  std::vector<float> f(blob.size() / sizeof(float));
  if (!blob.empty()) std::memcpy(f.data(), blob.data(), blob.size());
  std::vector<StoredFrame> frames(f.size() / per_frame);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const float* p = f.data() + i * per_frame;
    StoredFrame& k = frames[i];
    k.t = p[0];
    k.q_right = p[1];
    k.q_left = p[2];
    k.X_WG = read_pose(p + kFrameHead);
    k.X_WO = read_pose(p + kFrameHead + kPoseFloats);
    for (std::size_t n = 0; n < neighbours; ++n) k.X_WN.push_back(read_pose(p + kFrameHead + kPoseFloats * (2 + n)));
  }
  for (const nlohmann::json& ev : layout["events"]) {
    if (!ev.is_array() || ev.size() != 2 || !ev[0].is_number_unsigned() || !ev[1].is_string() ||
        ev[0].get<std::size_t>() >= frames.size())
      throw damaged();
    frames[ev[0].get<std::size_t>()].event = ev[1].get<std::string>();
  }
  return frames;
}

}  // namespace glab::keyframe_codec
