// Minimal PNG encoder: 8-bit RGB, one IDAT chunk compressed with zlib.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace surfcap {

/// `rgb` holds width * height * 3 bytes, row by row from the top. `text` goes into a tEXt chunk
/// ("Description").
std::string EncodePng(int width, int height, const std::vector<std::uint8_t>& rgb,
                      const std::string& text = "");

}  // namespace surfcap
