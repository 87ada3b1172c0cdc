// A PLY file's header: its format, its elements and their typed properties, and where the body starts.
// Shared by the input check (input_validation.cc) and surfcap's own PLY reader (ply_reader.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace surfcap {

enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };
/// Bytes of one value in a binary body.
int PlyTypeSize(PlyType t);

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat32;  ///< A list's item type.
  bool is_list = false;
  PlyType count_type = PlyType::kUint8;  ///< A list's length type.
};

struct PlyElement {
  std::string name;
  std::int64_t count = 0;
  std::vector<PlyProperty> properties;
  std::int64_t fixed_size = 0;     ///< Bytes of the scalar properties of one record (binary).
  std::int64_t list_min_size = 0;  ///< Bytes its lists need at least (their lengths; a face's 3 indices).
  /// The index of the property called `name`, or -1.
  int Find(const std::string& name) const;
};

enum class PlyFormat { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  size_t body_offset = 0;  ///< The first byte after end_header's line.
  /// The element called `name`, or nullptr.
  const PlyElement* Find(const std::string& name) const;
};

/// Parses the header of the PLY file `data`. Throws InputError naming `path` for a missing magic line or
/// end_header, an unknown format, type or line, or a bad count (at most 2^31).
PlyHeader ParsePlyHeader(const std::string& path, const std::string& data);

}  // namespace surfcap
