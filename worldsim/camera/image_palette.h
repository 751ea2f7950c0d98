// The image camera's palette: the YUV colour of every surface it paints, at
// full light (lighting 1.0), before shading, blur and noise.
//
// PROVIDES: base_yuv(ColourClass) for the field's colour-coded surfaces, the
//           robot body colour, and the background hall's clutter colours
//           (including skin tones and orange-ish distractors: the seed's
//           referee arm, section 3.1 and 4.2.3).
//
// Values are BT.601 full-range YUV (U = Cb, V = Cr, 128 = no chroma)
// computed from the sRGB values beside them; docs/vision.md lists them.
#pragma once

#include <array>
#include <cstdint>

#include "common/core/colour_class.h"

namespace legged::worldsim {

struct Yuv {
  float y = 0, u = 128, v = 128;
};

// Base colour of a field surface class at full light. kUnclassified has no
// surface of its own (robot bodies and background are separate).
Yuv base_yuv(ColourClass c);

// The dark robot body (legs, head, lower box): RGB (35,35,38).
Yuv robot_body_yuv();

// The hall beyond the walls: clutter colours the background draws from.
enum class HallColour : uint8_t {
  kGreyLight,
  kGreyDark,
  kBlack,
  kBeige,
  kBrown,
  kNavy,
  kWood,
  kFloor,
  kSkin,       // referee / audience arms and faces
  kSkinDark,
  kOrangeish,  // tan shirt, orange-ish posters: the ball's impostors
  kCount
};
Yuv hall_yuv(HallColour c);

}  // namespace legged::worldsim
