#include "pipeline/stl_reader.h"

#include <cstdint>
#include <cstring>

#include <tbb/parallel_for.h>

#include "pipeline/errors.h"

namespace surfcap {

SurfaceSamples ReadBinaryStl(const std::string& path, const std::string& data) {
  constexpr size_t kHeader = 84, kRecord = 50;
  std::uint32_t n = 0;
  if (data.size() >= kHeader) std::memcpy(&n, data.data() + 80, 4);
  if (data.size() < kHeader || data.size() != kHeader + kRecord * std::uint64_t(n) || n == 0) {
    throw InputError(path, "not a complete binary STL");
  }
  if (n > static_cast<std::uint32_t>(INT32_MAX / 3)) throw InputError(path, "too many triangles");
  SurfaceSamples s;
  s.positions_m.resize(3 * size_t(n));
  s.faces.resize(n);
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, n, 1 << 14), [&](const auto& range) {
    for (std::uint32_t t = range.begin(); t != range.end(); ++t) {
      float xyz[9];
      std::memcpy(xyz, data.data() + kHeader + kRecord * size_t(t) + 12, sizeof xyz);  // after the normal
      for (int c = 0; c < 3; ++c) {
        s.positions_m[3 * size_t(t) + c] = Eigen::Vector3d(xyz[3 * c], xyz[3 * c + 1], xyz[3 * c + 2]);
      }
      const int first = 3 * static_cast<int>(t);
      s.faces[t] = {first, first + 1, first + 2};
    }
  });
  return s;
}

}  // namespace surfcap
