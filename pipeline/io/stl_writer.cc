#include "pipeline/io/stl_writer.h"

#include <cstdint>
#include <cstring>

namespace surfcap {

std::string EncodeBinaryStl(const SurfaceSamples& mesh, double metres_per_unit, const std::string& header) {
  std::string out(80, ' ');
  std::memcpy(&out[0], header.data(), std::min<size_t>(80, header.size()));
  const std::uint32_t n = static_cast<std::uint32_t>(mesh.faces.size());
  out.append(reinterpret_cast<const char*>(&n), 4);
  auto put = [&out](float v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d a = mesh.positions_m[f[0]] / metres_per_unit,
                          b = mesh.positions_m[f[1]] / metres_per_unit,
                          c = mesh.positions_m[f[2]] / metres_per_unit;
    Eigen::Vector3d normal = (b - a).cross(c - a);
    if (normal.norm() > 0) normal.normalize();
    for (const Eigen::Vector3d& v : {normal, a, b, c}) {
      for (int k = 0; k < 3; ++k) put(static_cast<float>(v[k]));
    }
    out.append(2, '\0');
  }
  return out;
}

}  // namespace surfcap
