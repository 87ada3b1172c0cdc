// CAD test parts built with OpenCASCADE and written as STEP, IGES or BREP files: the truth of the CAD
// tests is the closed-form curvature of each primitive, or the exact curvature of each node's face.
#pragma once

#include <string>

namespace surfcap::test {

enum class Primitive {
  kCylinder,      ///< Solid cylinder R 20 x 60 mm, with caps.
  kSphere,        ///< Solid sphere R 40 mm.
  kCone,          ///< Solid cone R 30 -> 10 mm over 50 mm.
  kTorus,         ///< Solid torus R 50, r 15 mm.
  kHalfCylinder,  ///< One open face: half a cylinder R 200 mm, 190 mm long (a sheet, no caps).
  kFilletedBox,   ///< Box 120 x 80 x 40 mm, every edge filleted r 10, a cylindrical boss r 15 x 20 fused on
                  ///< top.
};

/// Writes `primitive` to `path` as STEP (.step), IGES (.igs) or BREP (.brep). Returns false if
/// OpenCASCADE could not build or write it.
bool WritePrimitive(Primitive primitive, const std::string& path);

/// One open face: the lateral surface of a cylinder (radius, length in mm; axis z from z = 0), or of a
/// cone frustum when `top_radius_mm` differs from `radius_mm`. Written as WritePrimitive writes.
bool WriteOpenTube(double radius_mm, double top_radius_mm, double length_mm, const std::string& path);

}  // namespace surfcap::test
