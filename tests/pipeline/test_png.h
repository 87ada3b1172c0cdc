// Reading a PNG back in the tests (Cairo decodes it): its size and what its pixels show.
#pragma once

#include <cairo.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <string>

namespace surfcap::test {

struct PngContent {
  bool valid = false;
  int width = 0, height = 0;
  double non_white_share = 0;  ///< Of the pixels in the region asked for.
  int distinct_colours = 0;    ///< In that region (up to 100,000 counted).
  /// Of the region's pixels, those with a saturated colour (largest minus smallest channel > 60): a
  /// colour map's, not the black, grey and white of text, lines and tables.
  double colourful_share = 0;
};

/// Decodes `png` and looks at the pixels of [x0, x1) x [y0, y1) (clipped; x1 = -1: to the edge).
inline PngContent InspectPng(const std::string& png, int x0 = 0, int y0 = 0, int x1 = -1, int y1 = -1) {
  struct Reader {
    const std::string& bytes;
    size_t at = 0;
  } reader{png};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(
      [](void* closure, unsigned char* data, unsigned int length) {
        auto* r = static_cast<Reader*>(closure);
        if (r->at + length > r->bytes.size()) return CAIRO_STATUS_READ_ERROR;
        std::copy(r->bytes.begin() + r->at, r->bytes.begin() + r->at + length, data);
        r->at += length;
        return CAIRO_STATUS_SUCCESS;
      },
      &reader);
  PngContent c;
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    c.valid = true;
    c.width = cairo_image_surface_get_width(s);
    c.height = cairo_image_surface_get_height(s);
    cairo_surface_flush(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    if (x1 < 0 || x1 > c.width) x1 = c.width;
    if (y1 < 0 || y1 > c.height) y1 = c.height;
    std::set<std::uint32_t> colours;
    long non_white = 0, colourful = 0, total = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const std::uint32_t p = *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x);
        ++total;
        non_white += (p & 0xffffffu) != 0xffffffu && (p >> 24) != 0;
        if (colours.size() < 100000) colours.insert(p);
        const int r = (p >> 16) & 255, g = (p >> 8) & 255, b = p & 255;
        colourful += std::max({r, g, b}) - std::min({r, g, b}) > 60;
      }
    }
    c.non_white_share = total > 0 ? static_cast<double>(non_white) / total : 0;
    c.distinct_colours = static_cast<int>(colours.size());
    c.colourful_share = total > 0 ? static_cast<double>(colourful) / total : 0;
  }
  cairo_surface_destroy(s);
  return c;
}

}  // namespace surfcap::test
