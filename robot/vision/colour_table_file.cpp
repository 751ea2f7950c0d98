// The colour-table file (robot/vision/colour_table_format.md): serialise,
// parse with every check the format promises, and the file I/O around them.
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "robot/vision/colour_table.h"
#include "robot/vision/crc32.h"

namespace legged::robot::vision {
namespace {

constexpr char kMagic[8] = {'L', 'G', 'C', 'O', 'L', 'T', 'A', 'B'};
constexpr uint32_t kVersion = 1;
constexpr size_t kFixedHeaderBytes = 20;  // magic, version, file size, plane count
constexpr size_t kChecksumBytes = 4;

void put_u16(std::vector<uint8_t>& out, uint32_t v) {
  out.push_back(static_cast<uint8_t>(v));
  out.push_back(static_cast<uint8_t>(v >> 8));
}
void put_u32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
uint32_t get_u16(const uint8_t* p) { return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8; }
uint32_t get_u32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 | static_cast<uint32_t>(p[2]) << 16 |
         static_cast<uint32_t>(p[3]) << 24;
}

size_t file_size_for(size_t planes) {
  return kFixedHeaderBytes + 2 * (planes + 1) + planes * ColourTable::kPlaneCells + kChecksumBytes;
}

Status error(std::string_view source, const std::string& what) {
  return Status::Error(std::string(source) + ": " + what);
}

}  // namespace

std::vector<uint8_t> ColourTable::serialise() const {
  const size_t planes = static_cast<size_t>(plane_count());
  const size_t total = file_size_for(planes);
  std::vector<uint8_t> out;
  out.reserve(total);
  out.insert(out.end(), std::begin(kMagic), std::end(kMagic));
  put_u32(out, kVersion);
  put_u32(out, static_cast<uint32_t>(total));
  put_u32(out, static_cast<uint32_t>(planes));
  for (int b : boundaries_) put_u16(out, static_cast<uint32_t>(b));
  const auto* cells = reinterpret_cast<const uint8_t*>(cells_.data());
  out.insert(out.end(), cells, cells + cells_.size());
  put_u32(out, crc32(out.data(), out.size()));
  return out;
}

Expected<ColourTable> ColourTable::parse(const uint8_t* data, size_t size, std::string_view source) {
  // Magic first (on as many bytes as there are), so any foreign file is named
  // as such rather than as a truncated table.
  if (size == 0 || std::memcmp(data, kMagic, std::min(size, sizeof kMagic)) != 0) {
    return error(source, "not a colour table (bad magic; expected \"LGCOLTAB\")");
  }
  if (size < kFixedHeaderBytes + kChecksumBytes) {
    return error(source, "truncated (" + std::to_string(size) + " bytes, shorter than the header)");
  }
  const uint32_t version = get_u32(data + 8);
  if (version != kVersion) {
    return error(source, "unsupported colour table version " + std::to_string(version) + " (this build reads version " +
                             std::to_string(kVersion) + ")");
  }
  const uint32_t declared = get_u32(data + 12);
  if (size < declared) {
    return error(source, "truncated (" + std::to_string(size) + " of " + std::to_string(declared) + " bytes)");
  }
  if (size > declared) {
    return error(source,
                 "trailing bytes (" + std::to_string(size) + " bytes, header says " + std::to_string(declared) + ")");
  }
  const uint32_t stored_crc = get_u32(data + size - kChecksumBytes);
  if (crc32(data, size - kChecksumBytes) != stored_crc) {
    return error(source, "checksum mismatch (file corrupted?)");
  }
  // The checksum holds, so what follows are writer bugs, not bit rot.
  const uint32_t planes = get_u32(data + 16);
  if (planes < 1 || planes > static_cast<uint32_t>(kMaxPlanes) || file_size_for(planes) != size) {
    return error(source,
                 "inconsistent header (" + std::to_string(planes) + " planes in " + std::to_string(size) + " bytes)");
  }
  std::vector<int> boundaries(planes + 1);
  const uint8_t* p = data + kFixedHeaderBytes;
  for (uint32_t i = 0; i <= planes; ++i, p += 2) boundaries[i] = static_cast<int>(get_u16(p));
  if (Status s = validate_boundaries(boundaries); !s.ok()) return error(source, s.message());
  ColourTable table(std::move(boundaries));
  for (size_t i = 0; i < table.cells_.size(); ++i) {
    if (p[i] >= kColourClassCount) {
      return error(source, "invalid colour class " + std::to_string(p[i]) + " in plane " +
                               std::to_string(i / kPlaneCells) + " (u " + std::to_string((i >> 8) & 0xFF) + ", v " +
                               std::to_string(i & 0xFF) + ")");
    }
  }
  std::memcpy(table.cells_.data(), p, table.cells_.size());
  return table;
}

Status ColourTable::save(const std::string& path) const {
  const std::vector<uint8_t> bytes = serialise();
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return error(path, std::string("cannot write: ") + std::strerror(errno));
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      return error(path, "write failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    return error(path, "cannot replace: " + why);
  }
  return Status::Ok();
}

Expected<ColourTable> ColourTable::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return error(path, std::string("cannot open: ") + std::strerror(errno));
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return error(path, "read failed");
  return parse(bytes.data(), bytes.size(), path);
}

}  // namespace legged::robot::vision
