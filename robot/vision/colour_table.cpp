// ColourTable: planes and cells. The file format lives in
// colour_table_file.cpp.
#include "robot/vision/colour_table.h"

#include <string>
#include <utility>

namespace legged::robot::vision {

std::vector<int> ColourTable::default_plane_boundaries() {
  return {0, 16, 24, 32, 40, 48, 56, 64, 80, 96, 112, 144, 176, 208, 256};
}

ColourTable::ColourTable() : ColourTable(default_plane_boundaries()) {}

ColourTable::ColourTable(std::vector<int> boundaries) : boundaries_(std::move(boundaries)) {
  const int planes = plane_count();
  cells_.assign(static_cast<size_t>(planes) * kPlaneCells, ColourClass::kUnclassified);
  int plane = 0;
  for (int y = 0; y < 256; ++y) {
    while (y >= boundaries_[plane + 1]) ++plane;
    plane_of_y_[y] = static_cast<uint8_t>(plane);
    plane_offset_[y] = static_cast<uint32_t>(static_cast<size_t>(plane) * kPlaneCells);
  }
}

Status ColourTable::validate_boundaries(const std::vector<int>& b) {
  if (b.size() < 2 || b.size() > static_cast<size_t>(kMaxPlanes) + 1) {
    return Status::Error("plane boundaries: need 2.." + std::to_string(kMaxPlanes + 1) + " values (1.." +
                         std::to_string(kMaxPlanes) + " planes), got " + std::to_string(b.size()));
  }
  if (b.front() != 0 || b.back() != 256) {
    return Status::Error("plane boundaries: must start at 0 and end at 256, got " + std::to_string(b.front()) + ".." +
                         std::to_string(b.back()));
  }
  for (size_t i = 1; i < b.size(); ++i) {
    if (b[i] <= b[i - 1]) {
      return Status::Error("plane boundaries: not strictly increasing at index " + std::to_string(i) + " (" +
                           std::to_string(b[i - 1]) + " then " + std::to_string(b[i]) + ")");
    }
  }
  return Status::Ok();
}

Expected<ColourTable> ColourTable::create(const std::vector<int>& boundaries) {
  if (Status s = validate_boundaries(boundaries); !s.ok()) return s;
  return ColourTable(boundaries);
}

void ColourTable::fill(int plane, uint8_t u_min, uint8_t u_max, uint8_t v_min, uint8_t v_max, ColourClass c) {
  for (int u = u_min; u <= u_max; ++u) {
    for (int v = v_min; v <= v_max; ++v) {
      cells_[index(plane, static_cast<uint8_t>(u), static_cast<uint8_t>(v))] = c;
    }
  }
}

}  // namespace legged::robot::vision
