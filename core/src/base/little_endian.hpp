#pragma once
// Little-endian integers read from a file's bytes (GLB chunks, BMP headers),
// whatever the host's byte order.

#include <cstdint>

namespace fur {

inline std::uint32_t readU16(const unsigned char* p)
{
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8;
}

inline std::uint32_t readU32(const unsigned char* p)
{
    return readU16(p) | readU16(p + 2) << 16;
}

} // namespace fur
