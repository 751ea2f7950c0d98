// ColourTable: the onboard colour look-up of the seed (sections 3.1, 3.2).
//
// REQUIRES: plane boundaries (the Y ranges of the brightness planes) and, per
//           plane, the colour class of every <U,V> cell, as the offline
//           trainer (tools/) writes them into a colour-table file.
// PROVIDES: classify(y, u, v) -> ColourClass: the plane of Y by a 256-entry
//           table, then one look-up by <U,V> in that plane's table. A cell
//           nobody trained stays ColourClass::kUnclassified.
//
// Planes. Y is split into contiguous planes [b[i], b[i+1]) given by the
// boundaries b[0] = 0 < b[1] < ... < b[n] = 256, 1 <= n <= kMaxPlanes. The
// default is the seed's 2000 configuration: 14 planes of unequal size,
// denser at low Y, where dark uniform colours must be told from black:
//   0,16,24,32,40,48,56,64,80,96,112,144,176,208,256
// (widths 16, 8 x6, 16 x3, 32 x3, 48).
//
// UV resolution. Each plane holds the full 256x256 <U,V> grid, one byte per
// cell (64 KiB a plane, 896 KiB for 14 planes): no quantisation of U and V,
// so a trained cell means exactly one chroma value. An image touches only
// the few cells its colours occupy, so the table's size costs little cache.
//
// Files. save()/load() use the versioned binary format documented in
// robot/vision/colour_table_format.md (magic, version, size, boundaries,
// payload, CRC-32). load() refuses truncated, corrupted, wrong-magic and
// wrong-version files; every error message starts with the file's path.
//
// Value type: copyable, no global state; classify() is const and safe to
// call from several threads at once.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/core/colour_class.h"
#include "common/core/status.h"

namespace legged::robot::vision {

class ColourTable {
 public:
  static constexpr int kMaxPlanes = 64;
  static constexpr int kUvCells = 256;  // per axis, per plane
  static constexpr size_t kPlaneCells = static_cast<size_t>(kUvCells) * kUvCells;

  // The seed's 14 unequal planes (see the header comment).
  static std::vector<int> default_plane_boundaries();

  // Default planes, every cell unclassified.
  ColourTable();

  // Planes from `boundaries`; an error names what is wrong with them.
  static Expected<ColourTable> create(const std::vector<int>& boundaries);

  // Checks boundaries: 2..kMaxPlanes+1 values, 0 first, 256 last, strictly
  // increasing. The message has no "<where>: " prefix; callers add theirs.
  static Status validate_boundaries(const std::vector<int>& boundaries);

  int plane_count() const { return static_cast<int>(boundaries_.size()) - 1; }
  const std::vector<int>& plane_boundaries() const { return boundaries_; }
  int plane_of(uint8_t y) const { return static_cast<int>(plane_of_y_[y]); }

  // The fast path: two table look-ups, no branch.
  ColourClass classify(uint8_t y, uint8_t u, uint8_t v) const {
    return cells_[plane_offset_[y] + (static_cast<size_t>(u) << 8) + v];
  }

  // Cell access. `plane` must be in [0, plane_count()).
  ColourClass at(int plane, uint8_t u, uint8_t v) const { return cells_[index(plane, u, v)]; }
  void set(int plane, uint8_t u, uint8_t v, ColourClass c) { cells_[index(plane, u, v)] = c; }
  // Sets every cell with u_min <= u <= u_max and v_min <= v <= v_max.
  void fill(int plane, uint8_t u_min, uint8_t u_max, uint8_t v_min, uint8_t v_max, ColourClass c);

  // The file image of the table (see colour_table_format.md), and back.
  // parse() names `source` (a path, usually) in its error messages.
  std::vector<uint8_t> serialise() const;
  static Expected<ColourTable> parse(const uint8_t* data, size_t size, std::string_view source);

  // Writes the file atomically (a temporary beside it, then rename).
  Status save(const std::string& path) const;
  static Expected<ColourTable> load(const std::string& path);

  bool operator==(const ColourTable& other) const { return boundaries_ == other.boundaries_ && cells_ == other.cells_; }
  bool operator!=(const ColourTable& other) const { return !(*this == other); }

 private:
  explicit ColourTable(std::vector<int> boundaries);
  static size_t index(int plane, uint8_t u, uint8_t v) {
    return static_cast<size_t>(plane) * kPlaneCells + (static_cast<size_t>(u) << 8) + v;
  }

  std::vector<int> boundaries_;
  std::array<uint8_t, 256> plane_of_y_{};
  std::array<uint32_t, 256> plane_offset_{};  // plane_of_y_[y] * kPlaneCells
  std::vector<ColourClass> cells_;            // plane-major, then U, then V
};

}  // namespace legged::robot::vision
