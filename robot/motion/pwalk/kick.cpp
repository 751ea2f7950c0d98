#include "robot/motion/pwalk/kick.h"

#include "common/core/geometry.h"

namespace legged::robot::pwalk {
namespace {

std::array<double, 12> pose_deg_to_rad(const std::array<double, 12>& deg) {
  std::array<double, 12> rad{};
  for (size_t i = 0; i < deg.size(); ++i) rad[i] = deg_to_rad(deg[i]);
  return rad;
}

}  // namespace

const std::array<std::array<double, 12>, kKickSets>& kick_sets_rad() {
  static const std::array<std::array<double, 12>, kKickSets> kSets = {
      pose_deg_to_rad({10, 100, 30, 10, 100, 30, 10, -15, 95, 10, -15, 95}),
      pose_deg_to_rad({10, 20, 10, 10, 20, 10, 10, -15, 95, 10, -15, 95}),
  };
  return kSets;
}

}  // namespace legged::robot::pwalk
