// CRC-32 (IEEE 802.3: reflected polynomial 0xEDB88320, initial value and
// final XOR 0xFFFFFFFF), the checksum of the colour-table file. The check
// value of the ASCII bytes "123456789" is 0xCBF43926.
#pragma once

#include <cstddef>
#include <cstdint>

namespace legged::robot::vision {

// The CRC of `size` bytes at `data`. To checksum in pieces, pass the
// previous result as `crc` (start from 0).
uint32_t crc32(const uint8_t* data, size_t size, uint32_t crc = 0);

}  // namespace legged::robot::vision
