// Checks an input file's header and sizes before any library parses it: assimp 5.2.5 and PCL 1.13
// crash (SIGSEGV) on a PLY without end_header, a truncated body or a non-PCD file, and allocate
// gigabytes for huge counts in a tiny header (each measured with those versions).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace surfcap {

enum class InputFormat { kStlBinary, kStlAscii, kPly, kObj, kOff, kPcd, kXyz, kStep, kIges, kBrep };
const char* InputFormatName(InputFormat f);

/// STEP, IGES or OpenCASCADE BREP: a CAD model, read by OpenCASCADE and analysed on its exact surface.
bool IsCadFormat(InputFormat f);
/// Whether `path`'s extension is a CAD format's (.step .stp .iges .igs .brep, any case).
bool IsCadFileName(const std::string& path);

struct InputInfo {
  InputFormat format = InputFormat::kStlBinary;
  bool has_faces = false;          ///< A mesh (assimp) or a point cloud (PCL / XYZ reader).
  std::int64_t vertex_count = -1;  ///< Declared count where the header gives one, else -1.
  std::int64_t face_count = -1;
  bool has_normals = false;  ///< Clouds: normal_x/nx fields present.
};

/// A header's element count: decimal digits only, below 2^31 (what surfcap accepts in every header).
bool ParseHeaderCount(const std::string& token, std::int64_t& out);

/// Validates the contents `data` of the file `path` and tells how to load it. Throws
/// SurfcapError(kExitBadInput) naming the file and the problem: missing, empty, unknown extension, truncated,
/// malformed header, counts the file is too short to hold.
InputInfo ValidateInput(const std::string& path, const std::string& data);

/// A PLY file checked from its header before its body is read: `head` is the file's first bytes (at least
/// its header, up to 1 MB, whole), `file_bytes` its size. Returns the header's info (a binary body's size
/// checked: a truncated file is refused as ValidateInput would, without reading it), or nullopt when `path`
/// is not a .ply. An ASCII body's lines are left to ValidateInput.
std::optional<InputInfo> ValidatePlyHead(const std::string& path, const std::string& head,
                                         std::int64_t file_bytes);

}  // namespace surfcap
