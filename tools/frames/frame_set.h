// Labelled frame sets on disk: what render_frames writes and colour_trainer
// reads (format documented in docs/vision.md, "Labelled frame sets").
//
// A set is a directory holding index.json and, per frame, <name>.yuv
// (width*height*3 bytes, Y U V per pixel, row-major) and <name>.labels
// (width*height bytes, one ColourClass number per pixel).
//
// Errors are values: every message starts with the offending path.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/core/colour_class.h"
#include "common/core/status.h"

namespace legged::tools {

constexpr const char* kFrameSetFormat = "legged-labelled-frames";
constexpr int kFrameSetVersion = 1;

struct LabelledFrame {
  std::string name;        // file stem, e.g. frame_0001
  double lighting = 1.0;
  std::vector<uint8_t> yuv;        // width * height * 3
  std::vector<ColourClass> labels;  // width * height
  nlohmann::json meta = nlohmann::json::object();  // pose, objects, ...: copied into index.json
};

struct FrameSet {
  int width = 0;
  int height = 0;
  nlohmann::json generator = nlohmann::json::object();  // how the set was made
  std::vector<LabelledFrame> frames;
};

// Writes the frames' files and index.json into `dir` (created if missing;
// existing files of the same names are replaced).
Status write_frame_set(const std::string& dir, const FrameSet& set);

// Reads index.json and every frame it lists; checks format, version, sizes
// and that every label is a valid ColourClass.
Expected<FrameSet> read_frame_set(const std::string& dir);

}  // namespace legged::tools
