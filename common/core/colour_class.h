// The colour classes of the seed's vision (chapter 3): the classes a pixel
// can be labelled with and blobs are formed from. The numbering is part of
// the wire contract (Blob.colour) and of the colour-table file format.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace legged {

enum class ColourClass : uint8_t {
  kUnclassified = 0,
  kOrange = 1,      // ball
  kBlue = 2,        // goal, beacon band
  kYellow = 3,      // goal, beacon band
  kPink = 4,        // beacon band
  kGreen = 5,       // beacon band (the darker green of the seed's beacons)
  kFieldGreen = 6,  // carpet ("light green" in the seed)
  kRobotRed = 7,    // uniform patch ("dark red")
  kRobotBlue = 8,   // uniform patch ("dark blue")
  kWhite = 9,       // border walls, beacon bases
};
constexpr int kColourClassCount = 10;

inline const char* colour_class_name(ColourClass c) {
  switch (c) {
    case ColourClass::kUnclassified: return "unclassified";
    case ColourClass::kOrange: return "orange";
    case ColourClass::kBlue: return "blue";
    case ColourClass::kYellow: return "yellow";
    case ColourClass::kPink: return "pink";
    case ColourClass::kGreen: return "green";
    case ColourClass::kFieldGreen: return "field_green";
    case ColourClass::kRobotRed: return "robot_red";
    case ColourClass::kRobotBlue: return "robot_blue";
    case ColourClass::kWhite: return "white";
  }
  return "unclassified";
}

inline std::optional<ColourClass> colour_class_from_wire(uint8_t v) {
  if (v >= kColourClassCount) return std::nullopt;
  return static_cast<ColourClass>(v);
}

}  // namespace legged
