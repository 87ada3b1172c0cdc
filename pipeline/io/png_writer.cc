#include "pipeline/io/png_writer.h"

#include <zlib.h>

#include <array>
#include <stdexcept>

namespace surfcap {
namespace {

std::uint32_t Crc32(const std::string& data, size_t from) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (size_t i = from; i < data.size(); ++i)
    c = table[(c ^ static_cast<std::uint8_t>(data[i])) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

void PutBigEndian(std::string& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out += static_cast<char>((v >> s) & 0xFF);
}

void Chunk(std::string& png, const char* type, const std::string& data) {
  PutBigEndian(png, static_cast<std::uint32_t>(data.size()));
  const size_t start = png.size();
  png += type;
  png += data;
  PutBigEndian(png, Crc32(png, start));
}

}  // namespace

std::string EncodePng(int width, int height, const std::vector<std::uint8_t>& rgb, const std::string& text) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<size_t>(width) * height * 3) {
    throw std::invalid_argument("EncodePng: image size mismatch");
  }
  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string header;
  PutBigEndian(header, width);
  PutBigEndian(header, height);
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, no filter, no interlace
  Chunk(png, "IHDR", header);
  if (!text.empty()) Chunk(png, "tEXt", std::string("Description") + '\0' + text);
  // Scanlines with PNG's "Sub" filter (type 1: each byte minus the same channel of the pixel to its
  // left): colour maps and flat backgrounds become runs of small numbers, which deflate's fastest
  // level packs better than level 6 packs the unfiltered bytes.
  std::string raw;
  raw.reserve(static_cast<size_t>(height) * (width * 3 + 1));
  for (int y = 0; y < height; ++y) {
    raw += '\1';
    const std::uint8_t* row = rgb.data() + static_cast<size_t>(y) * width * 3;
    for (int i = 0; i < width * 3; ++i) raw += static_cast<char>(row[i] - (i >= 3 ? row[i - 3] : 0));
  }
  uLongf size = compressBound(raw.size());
  std::string z(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(&z[0]), &size, reinterpret_cast<const Bytef*>(raw.data()),
                raw.size(), Z_BEST_SPEED) != Z_OK) {  // 3-4x faster than level 6; files ~20 % larger
    throw std::runtime_error("EncodePng: zlib failed");
  }
  z.resize(size);
  Chunk(png, "IDAT", z);
  Chunk(png, "IEND", "");
  return png;
}

}  // namespace surfcap
