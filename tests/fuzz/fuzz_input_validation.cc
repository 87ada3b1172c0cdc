// Header and size validation of every format, in memory: the first byte picks the format.
#include <cstdint>
#include <string>

#include "pipeline/io/errors.h"
#include "pipeline/io/input_validation.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  static const char* kNames[] = {"f.stl", "f.ply", "f.obj", "f.off", "f.pcd", "f.xyz", "f.step", "f.igs", "f.brep"};
  if (size == 0) return 0;
  const std::string content(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    surfcap::ValidateInput(kNames[data[0] % 9], content);
  } catch (const surfcap::SurfcapError&) {
  }
  return 0;
}
