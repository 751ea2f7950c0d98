#include "robot/perception/figure/png_writer.h"

#include <zlib.h>

#include <cstdio>
#include <fstream>

namespace legged::robot::figure {

namespace {

void put_u32(std::vector<uint8_t>* out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out->push_back(static_cast<uint8_t>(v >> shift));
}

// length, type, data, CRC-32 of type and data (PNG spec section 5.3).
void put_chunk(std::vector<uint8_t>* out, const char type[4], const std::vector<uint8_t>& data) {
  put_u32(out, static_cast<uint32_t>(data.size()));
  const size_t type_at = out->size();
  out->insert(out->end(), type, type + 4);
  out->insert(out->end(), data.begin(), data.end());
  const uLong crc = crc32(0L, out->data() + type_at, static_cast<uInt>(4 + data.size()));
  put_u32(out, static_cast<uint32_t>(crc));
}

}  // namespace

Expected<std::vector<uint8_t>> encode_png_rgb(const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    return Status::Error("png: image of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                         " has " + std::to_string(image.rgb.size()) + " bytes");
  }
  // Scanlines, each with filter type 0 (none).
  const size_t row_bytes = static_cast<size_t>(image.width) * 3;
  std::vector<uint8_t> raw;
  raw.reserve((row_bytes + 1) * image.height);
  for (int y = 0; y < image.height; ++y) {
    raw.push_back(0);
    const uint8_t* row = &image.rgb[y * row_bytes];
    raw.insert(raw.end(), row, row + row_bytes);
  }
  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<uint8_t> packed(packed_size);
  if (compress2(packed.data(), &packed_size, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK) {
    return Status::Error("png: zlib compression failed");
  }
  packed.resize(packed_size);

  std::vector<uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<uint8_t> ihdr;
  put_u32(&ihdr, static_cast<uint32_t>(image.width));
  put_u32(&ihdr, static_cast<uint32_t>(image.height));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // depth 8, RGB, deflate, filter 0, no interlace
  put_chunk(&out, "IHDR", ihdr);
  put_chunk(&out, "IDAT", packed);
  put_chunk(&out, "IEND", {});
  return out;
}

Status write_png_rgb(const std::string& path, const RgbImage& image) {
  auto bytes = encode_png_rgb(image);
  if (!bytes) return Status::Error(path + ": " + bytes.status().message());
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(bytes->data()), static_cast<std::streamsize>(bytes->size()));
    if (!f) return Status::Error(path + ": cannot write");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    return Status::Error(path + ": cannot rename the temporary file into place");
  }
  return Status::Ok();
}

}  // namespace legged::robot::figure
