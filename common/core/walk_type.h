// The walk types of the seed's makeParaWalk (seed 6.3 and the PWalk
// appendix), one vocabulary for the behaviour, PWalk, the configs, the wire
// and the world.
//
//   kFastTrot  trot with canter, low stance (the seed's walkType 0)
//   kTrot      plain trot, taller stance (1)
//   kKick      the two absolute leg poses of the kick (2)
//   kHeadOnly  makeParaHead: the head moves, the legs keep their last home
//              pose (the seed's walkType 1000; on the wire and in
//              journals the octet 255)
//
// The enumerators' values are the wire octet (idl/actuator.idl walk_type).
#pragma once

#include <cstdint>
#include <optional>

namespace legged {

enum class WalkType : uint8_t { kFastTrot = 0, kTrot = 1, kKick = 2, kHeadOnly = 255 };

inline constexpr uint8_t walk_type_octet(WalkType t) { return static_cast<uint8_t>(t); }

// The walk type of a wire or journal octet; nullopt for any other value.
inline constexpr std::optional<WalkType> walk_type_from_octet(uint8_t octet) {
  switch (octet) {
    case 0:
      return WalkType::kFastTrot;
    case 1:
      return WalkType::kTrot;
    case 2:
      return WalkType::kKick;
    case 255:
      return WalkType::kHeadOnly;
    default:
      return std::nullopt;
  }
}

// The two gaits (the walk types a team config's walk and a walk profile may
// name, 0 and 1 in their YAML), and their index in per-gait tables.
inline constexpr bool is_gait(WalkType t) { return t == WalkType::kFastTrot || t == WalkType::kTrot; }
inline constexpr int gait_index(WalkType t) { return t == WalkType::kFastTrot ? 0 : 1; }

inline constexpr const char* walk_type_name(WalkType t) {
  switch (t) {
    case WalkType::kFastTrot:
      return "fast_trot";
    case WalkType::kTrot:
      return "trot";
    case WalkType::kKick:
      return "kick";
    case WalkType::kHeadOnly:
      return "head_only";
  }
  return "?";
}

}  // namespace legged
