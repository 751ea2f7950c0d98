// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, initial and final
// value 0xFFFFFFFF): the checksum MCAP uses for chunks, the data section and
// the summary. Incremental: crc32_update(crc32_update(0, a), b) is the CRC of
// a followed by b. Pure; thread-safe.
#pragma once

#include <cstddef>
#include <cstdint>

namespace legged::matchlog {

// The CRC of `data` appended to bytes whose CRC was `crc` (0 for none).
uint32_t crc32_update(uint32_t crc, const void* data, size_t size);

inline uint32_t crc32_of(const void* data, size_t size) { return crc32_update(0, data, size); }

}  // namespace legged::matchlog
