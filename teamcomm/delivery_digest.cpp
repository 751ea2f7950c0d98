#include "teamcomm/delivery_digest.h"

#include <cstdio>
#include <cstring>

#include "common/core/hash.h"

namespace legged::teamcomm {

void DeliveryDigest::mix(uint64_t v) {
  for (int i = 0; i < 8; ++i) {
    hash_ ^= (v >> (8 * i)) & 0xffu;
    hash_ *= 1099511628211ull;
  }
}

void DeliveryDigest::mix(double v) {
  uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  mix(bits);
}

void DeliveryDigest::add(int64_t tick, const std::vector<TeamReport>& delivered) {
  mix(static_cast<uint64_t>(tick));
  mix(static_cast<uint64_t>(delivered.size()));
  for (const TeamReport& r : delivered) {
    mix(static_cast<uint64_t>(r.sender.wire()));
    mix(static_cast<uint64_t>(r.tick));
    for (double v : {r.pose.x_m, r.pose.y_m, r.pose.heading_rad, r.pose_confidence, r.ball_m.x, r.ball_m.y,
                     r.ball_confidence, r.ball_age_s}) {
      mix(v);
    }
    mix(static_cast<uint64_t>(r.ball_known) | static_cast<uint64_t>(r.role) << 8 |
        static_cast<uint64_t>(r.intention) << 16);
    ++reports_;
  }
  if (tick >= 0 && tick % kCheckpointTicks == 0) checkpoints_[tick] = hash_;
}

std::string DeliveryDigest::hex(uint64_t v) { return hex64(v); }

std::string DeliveryDigest::hex() const { return hex(hash_); }

}  // namespace legged::teamcomm
