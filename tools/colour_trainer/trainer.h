// The offline colour-table trainer (seed section 3.1): from hand- (here:
// ground-truth-) labelled YUV pixels to the onboard ColourTable.
//
// REQUIRES: labelled pixels (YUV bytes and a ColourClass per pixel), the Y
//           plane boundaries (default: the seed's 14 unequal planes) and the
//           TrainerParams.
// PROVIDES: a ColourTable and a report of what training did.
//
// Method, per Y plane and per colour class (every class but unclassified):
//  1. Histogram the class's pixels of that plane over the 256x256 <U,V> grid.
//     A class with fewer than min_pixels pixels in the plane gets no polygon.
//  2. Robust centre: the per-axis medians of U and V. Outlier rejection:
//     drop the outlier_fraction of the class's pixels farthest (Euclidean in
//     UV) from that centre.
//  3. The polygon: the convex hull of the remaining distinct <U,V> points,
//     grown by `margin` UV units (each edge moved outward), so held-out
//     pixels a noise step outside the training points still fall inside.
//  4. Rasterise every polygon into the plane; cells claimed by polygons of
//     two or more classes are dropped (left unclassified), as the seed 2000
//     trainer did to remove ambiguity.
//  5. Negative evidence (optional, on by default): a cell whose training
//     pixels labelled unclassified (background clutter, robot bodies)
//     outnumber those of the cell's class is cleared, so skin and orange-ish
//     background cannot sit inside the ball's polygon.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/core/colour_class.h"
#include "common/core/status.h"
#include "robot/vision/colour_table.h"

namespace legged::tools {

struct TrainerParams {
  std::vector<int> plane_boundaries = robot::vision::ColourTable::default_plane_boundaries();
  double outlier_fraction = 0.005;
  int min_pixels = 16;
  double margin = 1.5;
  bool negative_evidence = true;
  // Negative evidence reaches this many UV cells around each background
  // pixel (0: its own cell only).
  int negative_margin = 0;
};

// Accumulated training pixels: per plane and class a UV histogram.
class TrainingPixels {
 public:
  // Boundaries must be valid (ColourTable::validate_boundaries).
  explicit TrainingPixels(const std::vector<int>& boundaries);

  // `n` pixels: yuv holds 3n bytes, labels n classes; each counts `weight`
  // times (as that many copies would).
  void add(const uint8_t* yuv, const ColourClass* labels, size_t n, uint32_t weight = 1);

  int plane_count() const { return static_cast<int>(boundaries_.size()) - 1; }
  const std::vector<int>& boundaries() const { return boundaries_; }
  // Null if no pixel of `c` fell into `plane`.
  const std::vector<uint32_t>* histogram(int plane, ColourClass c) const {
    return hist_[static_cast<size_t>(plane) * kColourClassCount + static_cast<size_t>(c)].get();
  }
  uint64_t pixel_count() const { return pixels_; }

 private:
  std::vector<int> boundaries_;
  std::array<uint8_t, 256> plane_of_y_{};
  std::vector<std::unique_ptr<std::vector<uint32_t>>> hist_;  // plane * classes + class -> 65536 counts
  uint64_t pixels_ = 0;
};

// Growing the colour regions toward poorer light (seed 3.1: a table that
// still sees, with less accuracy, when lights go off). Dimming a scene's
// light by a factor k scales each pixel's Y by k; what it does to the
// chroma depends on the camera: a linear sensor scales (U-128, V-128) by k
// too (constant chromaticity), a camera that holds its saturation keeps
// them. Neither extreme is assumed: for each factor k each labelled pixel
// is also added as the pixels (k Y, 128 + s (U-128), 128 + s (V-128)) for
// chroma_samples values of s spread evenly over [k, 1], so every plane
// below the trained light gets each class's region over that whole band,
// and the usual hull, overlap and negative-evidence steps of the trainer
// apply to them as to measured pixels (unclassified pixels are dimmed too,
// so background clutter clears cells in the dark planes as well). The
// measured pixel itself is added chroma_samples times, so the training
// light weighs as much as each dimmer light: where a dimmed colour falls on
// a cell that background fills at the training light (a white wall in dim
// light is the hall's grey panel in full light), negative evidence weighs
// one light against one light.
struct LightGrowth {
  std::vector<double> factors;  // each in (0, 1); empty: no growth
  int chroma_samples = 5;       // >= 2: s = k .. 1
};
// Checks factors in (0, 1) and chroma_samples >= 2 ("" when valid).
std::string light_growth_problem(const LightGrowth& growth);
// Adds the n pixels (chroma_samples times) as TrainingPixels::add does, and
// their dimmed copies.
void add_with_light_growth(TrainingPixels* pixels, const uint8_t* yuv, const ColourClass* labels, size_t n,
                           const LightGrowth& growth);

// The measured table first: every cell `measured` classifies keeps its
// class, and only the cells it left unclassified take `grown`'s (a table
// trained with light growth from the same pixels), so the growth never
// overrides what the training light showed. Both must have the same planes.
Expected<robot::vision::ColourTable> fill_unclassified_cells(const robot::vision::ColourTable& measured,
                                                             const robot::vision::ColourTable& grown);

struct TrainReport {
  int polygons = 0;
  uint64_t cells_classified = 0;
  uint64_t cells_dropped_overlap = 0;
  uint64_t cells_cleared_negative = 0;
  uint64_t pixels_rejected_outlier = 0;
};

Expected<robot::vision::ColourTable> train_colour_table(const TrainingPixels& pixels, const TrainerParams& params,
                                                        TrainReport* report = nullptr);

// Per-class pixel accuracy of a table against ground truth.
struct Accuracy {
  std::array<uint64_t, kColourClassCount> total{};
  std::array<uint64_t, kColourClassCount> correct{};
  std::array<std::array<uint64_t, kColourClassCount>, kColourClassCount> confusion{};  // [truth][classified]

  void add(const Accuracy& other);
  uint64_t pixels() const;
  double overall() const;                  // correct / all pixels
  double of_class(ColourClass c) const;    // recall of c; 1 if c never occurs
  double of_colours() const;               // over pixels whose truth is a colour (not unclassified)
};

// Classifies the image with robot/vision's classify_image and scores it.
Accuracy score_image(const robot::vision::ColourTable& table, const uint8_t* yuv, const ColourClass* truth, int width,
                     int height);

}  // namespace legged::tools
