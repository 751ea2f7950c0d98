// What the robot sees, as a picture like the seed's Figure 7: three panels
// side by side, each the camera's size times `scale`:
//   1. the camera image as RGB (BT.601 full range, U = Cb, V = Cr);
//   2. the classified image in class colours (class_colour());
//   3. the classified image, darkened, with the recognised objects drawn:
//      a box around each blob recognition used (ball orange, beacons pink
//      with their partner band's colour, goals in their colour) and every
//      other blob of at least 4 pixels outlined in grey.
// In blob camera mode there is no image: panel 1 is grey and panel 2 paints
// each blob's bounding box in its class colour.
//
// REQUIRES: the frame's size, optionally its YUV image and label image
//           (null data = absent), the blobs and the Percepts made from them.
// PROVIDES: an RgbImage (png_writer.h) ready to write.
#pragma once

#include <array>

#include "common/core/blob.h"
#include "common/core/colour_class.h"
#include "robot/perception/figure/png_writer.h"
#include "robot/perception/percepts.h"
#include "robot/vision/image.h"

namespace legged::robot::figure {

// The display colour of each class (unclassified black).
std::array<uint8_t, 3> class_colour(ColourClass c);

// One YUV pixel as RGB.
std::array<uint8_t, 3> yuv_to_rgb(uint8_t y, uint8_t u, uint8_t v);

struct FrameFigureInput {
  int width_px = 0;
  int height_px = 0;
  vision::YuvImageView image;     // data null: blob mode
  vision::LabelImageView labels;  // data null: blob mode
  const BlobList* blobs = nullptr;
  const Percepts* percepts = nullptr;
};

RgbImage frame_figure(const FrameFigureInput& in, int scale = 4);

}  // namespace legged::robot::figure
