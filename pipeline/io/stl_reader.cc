#include "pipeline/io/stl_reader.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

#include "pipeline/io/errors.h"

namespace surfcap {

SurfaceSamples ReadBinaryStl(const std::string& path, const std::string& data, double metres_per_unit,
                             WeldResult* weld) {
  constexpr size_t kHeader = 84, kRecord = 50;
  std::uint32_t n = 0;
  if (data.size() >= kHeader) std::memcpy(&n, data.data() + 80, 4);
  if (data.size() < kHeader || data.size() != kHeader + kRecord * std::uint64_t(n) || n == 0) {
    throw InputError(path, "not a complete binary STL");
  }
  if (n > static_cast<std::uint32_t>(INT32_MAX / 3)) throw InputError(path, "too many triangles");
  auto corner = [&data](size_t c) {  // corner c = 3 t + k, after triangle t's normal
    float xyz[3];
    std::memcpy(xyz, data.data() + kHeader + kRecord * (c / 3) + 12 + 12 * (c % 3), sizeof xyz);
    return Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  };
  // A closed mesh has about half as many vertices as triangles.
  VertexWelder welder(n / 2 + 16);
  SurfaceSamples s;
  s.faces.reserve(n);
  WeldResult counts;
  const size_t corners = 3 * size_t(n);
  constexpr size_t kAhead = 16;  // see VertexWelder::Prefetch
  for (size_t c = 0; c < std::min(corners, kAhead); ++c) welder.Prefetch(corner(c));
  for (size_t c = 0; c < corners; c += 3) {
    std::array<int, 3> face;
    for (size_t k = 0; k < 3; ++k) {
      if (c + k + kAhead < corners) welder.Prefetch(corner(c + k + kAhead));
      face[k] = welder.Add(corner(c + k));
    }
    if (face[0] == face[1] || face[1] == face[2] || face[0] == face[2]) {
      ++counts.dropped_faces;
    } else {
      s.faces.push_back(face);
    }
  }
  s.positions_m.swap(welder.positions());
  for (Eigen::Vector3d& p : s.positions_m) p *= metres_per_unit;  // welded on the file's exact coordinates
  counts.merged_vertices = static_cast<int>(corners - s.positions_m.size());
  if (weld) *weld = counts;
  return s;
}

}  // namespace surfcap
