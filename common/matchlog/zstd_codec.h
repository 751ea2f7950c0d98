// zstd compression of MCAP chunk records (libzstd). Pure functions of their
// inputs; thread-safe (each call makes its own context).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "common/core/status.h"

namespace legged::matchlog {

// One zstd frame holding `bytes` (its content size recorded in the frame).
// `level`: zstd's 1 (fast) .. 19 (small).
Expected<std::string> zstd_compress(std::string_view bytes, int level);

// The bytes of one zstd frame, which must decompress to exactly
// `uncompressed_size` bytes; an error for a damaged frame or another size.
Expected<std::string> zstd_decompress(std::string_view frame, size_t uncompressed_size);

}  // namespace legged::matchlog
