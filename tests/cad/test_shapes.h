// CAD test parts built with OpenCASCADE and written as STEP or BREP files: the truth of the CAD tests
// is the closed-form curvature of each primitive.
#pragma once

#include <string>

namespace surfcap::test {

enum class Primitive { kCylinder, kSphere, kCone, kTorus };

/// Writes `primitive` (mm: cylinder R 20 x 60; sphere R 40; cone R 30 -> 10 over 50; torus R 50, r 15)
/// to `path` as STEP (.step), IGES (.igs) or BREP (.brep). Returns false if OpenCASCADE could not write it.
bool WritePrimitive(Primitive primitive, const std::string& path);

}  // namespace surfcap::test
