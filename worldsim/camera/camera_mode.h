// The world's two camera modes (docs/vision.md, README "Camera modes"):
//   - image: each robot gets the YUV image of its camera (image_camera.h)
//     and runs the whole onboard vision on it; the default of a match;
//   - blobs: each robot gets synthesised blobs (blob_camera.h); the fast
//     mode, no colour table involved.
#pragma once

#include <optional>
#include <string>

namespace legged::worldsim {

enum class CameraMode { kImage, kBlobs };

// "image" or "blobs"; nullopt for anything else.
inline std::optional<CameraMode> parse_camera_mode(const std::string& name) {
  if (name == "image") return CameraMode::kImage;
  if (name == "blobs") return CameraMode::kBlobs;
  return std::nullopt;
}

inline const char* camera_mode_name(CameraMode mode) { return mode == CameraMode::kImage ? "image" : "blobs"; }

}  // namespace legged::worldsim
