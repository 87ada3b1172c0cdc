#include "pipeline/io/cad_writer.h"

#include <unistd.h>

#include <cstdio>

#include "pipeline/io/errors.h"
#include "pipeline/io/reader_modules.h"

namespace surfcap {

void WriteHeightFieldStep(const HeightFieldSolid& field, const std::string& path) {
  if (field.nodes_per_side < 4 ||
      field.heights_m.size() != size_t(field.nodes_per_side) * field.nodes_per_side)
    throw SurfcapError(kExitInternal, path + ": a height field needs n x n heights, n >= 4");
  if (!(field.grid_half_width_m >= field.half_width_m && field.half_width_m > 0))
    throw SurfcapError(kExitInternal, path + ": the height grid must cover the part");
  const auto write = reinterpret_cast<HeightFieldStepWriter>(
      ModuleEntry("libsurfcap_occt_reader.so", kHeightFieldStepWriter, path));
  const std::string temporary = path + ".surfcap-tmp-" + std::to_string(::getpid());
  std::string error;
  const int code = write(field, temporary, error);
  if (code != 0) {
    std::remove(temporary.c_str());
    if (code == kExitIo) throw IoError(path, "cannot write it (is its folder there and writable?)");
    throw SurfcapError(kExitInternal, path + ": " + error);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw IoError(path, "cannot write it (rename failed)");
  }
}

}  // namespace surfcap
