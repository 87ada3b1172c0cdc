// A surface as the PLY surfcap writes (pipeline/io/ply_writer.h), for the reader tests and benchmarks.
#pragma once

#include "geometry/surface/surface_samples.h"
#include "pipeline/io/ply_writer.h"

namespace surfcap::test {

/// `m` in mm (float32), with a +z normal, a grey colour and quality 0 per vertex, and its faces if
/// `faces` (else a cloud).
inline PlyMesh AsPlyMesh(const SurfaceSamples& m, bool faces) {
  PlyMesh ply;
  for (const auto& p : m.positions_m) {
    ply.positions.push_back((p * 1e3).cast<float>());
    ply.normals.emplace_back(0, 0, 1);
    ply.colours.push_back({128, 128, 128, 255});
    ply.quality.push_back(0);
  }
  if (faces) ply.faces = m.faces;
  return ply;
}

}  // namespace surfcap::test
