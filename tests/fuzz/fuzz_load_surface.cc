// The whole loading path as a user hits it: a file on disk (the first byte picks the extension),
// validation, the library parse in its child process, welding, finiteness and unit checks.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "pipeline/io/errors.h"
#include "pipeline/io/load_surface.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  static const char* kExtensions[] = {".stl", ".ply",  ".obj", ".off", ".pcd",
                                      ".xyz", ".step", ".igs", ".brep"};
  if (size == 0) return 0;
  const std::string path = "/tmp/surfcap-fuzz-" + std::to_string(::getpid()) + kExtensions[data[0] % 9];
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data + 1, 1, size - 1, f);
  std::fclose(f);
  try {
    surfcap::LoadSurface(path, surfcap::LengthUnit::kMillimetre);
  } catch (const surfcap::SurfcapError&) {
  }
  ::unlink(path.c_str());
  return 0;
}
