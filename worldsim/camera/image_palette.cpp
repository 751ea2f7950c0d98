#include "worldsim/camera/image_palette.h"

namespace legged::worldsim {

Yuv base_yuv(ColourClass c) {
  switch (c) {
    case ColourClass::kFieldGreen: return {117, 101, 95};  // RGB (70,150,70) carpet
    case ColourClass::kWhite: return {229, 126, 128};      // RGB (230,230,225) walls, beacon bases
    case ColourClass::kPink: return {156, 136, 188};       // RGB (240,110,170) beacon band
    case ColourClass::kYellow: return {197, 40, 152};      // RGB (230,210,40) goal, beacon band
    case ColourClass::kBlue: return {88, 191, 94};         // RGB (40,90,200) goal, beacon band
    case ColourClass::kGreen: return {77, 118, 87};        // RGB (20,110,60) beacon band
    case ColourClass::kOrange: return {147, 56, 201};      // RGB (250,120,20) ball
    case ColourClass::kRobotRed: return {50, 114, 178};    // RGB (120,20,25) uniform
    case ColourClass::kRobotBlue: return {35, 165, 117};   // RGB (20,30,100) uniform
    case ColourClass::kUnclassified: break;
  }
  return robot_body_yuv();
}

Yuv robot_body_yuv() { return {35, 130, 128}; }

Yuv hall_yuv(HallColour c) {
  switch (c) {
    case HallColour::kGreyLight: return {165, 122, 131};  // RGB (170,165,155) warm grey wall
    case HallColour::kGreyDark: return {81, 130, 128};    // RGB (80,80,85)
    case HallColour::kBlack: return {25, 128, 128};       // RGB (25,25,25)
    case HallColour::kBeige: return {185, 108, 138};      // RGB (200,185,150)
    case HallColour::kBrown: return {87, 113, 145};       // RGB (110,80,60)
    case HallColour::kNavy: return {60, 145, 121};        // RGB (50,60,90) jeans
    case HallColour::kWood: return {119, 95, 157};        // RGB (160,110,60)
    case HallColour::kFloor: return {116, 125, 131};      // RGB (120,115,110)
    case HallColour::kSkin: return {183, 104, 158};       // RGB (225,170,140)
    case HallColour::kSkinDark: return {135, 103, 160};   // RGB (180,120,90)
    case HallColour::kOrangeish: return {164, 80, 171};   // RGB (225,150,80)
    case HallColour::kCount: break;
  }
  return {128, 128, 128};
}

}  // namespace legged::worldsim
