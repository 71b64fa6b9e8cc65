#pragma once
// The glTF and image loaders read files: each fuzz input is written to a
// file in a private temporary folder (on /dev/shm when there is one) first.
#include <cstdint>
#include <string>

namespace furfuzz {

// Writes `data` to <temp>/input<suffix> and returns the path.
std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& suffix);

} // namespace furfuzz
