#include "common/matchlog/zstd_codec.h"

#include <zstd.h>

namespace legged::matchlog {

Expected<std::string> zstd_compress(std::string_view bytes, int level) {
  std::string out(ZSTD_compressBound(bytes.size()), '\0');
  const size_t n = ZSTD_compress(out.data(), out.size(), bytes.data(), bytes.size(), level);
  if (ZSTD_isError(n)) return Status::Error(std::string("zstd: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

Expected<std::string> zstd_decompress(std::string_view frame, size_t uncompressed_size) {
  std::string out(uncompressed_size, '\0');
  const size_t n = ZSTD_decompress(out.data(), out.size(), frame.data(), frame.size());
  if (ZSTD_isError(n)) return Status::Error(std::string("zstd: ") + ZSTD_getErrorName(n));
  if (n != uncompressed_size) {
    return Status::Error("zstd: the chunk decompressed to " + std::to_string(n) + " bytes, its record says " +
                         std::to_string(uncompressed_size));
  }
  return out;
}

}  // namespace legged::matchlog
