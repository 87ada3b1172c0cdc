#include "pipeline/io/ply_header.h"

#include <map>
#include <sstream>

#include "pipeline/io/errors.h"
#include "pipeline/io/input_validation.h"

namespace surfcap {
namespace {

bool ParseType(const std::string& name, PlyType& out) {
  static const std::map<std::string, PlyType> types = {
      {"char", PlyType::kInt8},      {"int8", PlyType::kInt8},       {"uchar", PlyType::kUint8},
      {"uint8", PlyType::kUint8},    {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUint16},  {"uint16", PlyType::kUint16},   {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},    {"uint", PlyType::kUint32},     {"uint32", PlyType::kUint32},
      {"float", PlyType::kFloat32},  {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  const auto it = types.find(name);
  if (it == types.end()) return false;
  out = it->second;
  return true;
}

PlyProperty ParseProperty(const std::string& path, std::istringstream& line) {
  PlyProperty p;
  std::string type;
  line >> type;
  if (type == "list") {
    std::string count_type, item_type;
    line >> count_type >> item_type >> p.name;
    p.is_list = true;
    if (!ParseType(count_type, p.count_type) || !ParseType(item_type, p.type))
      throw InputError(path, "PLY list property '" + p.name + "' has an unknown type");
  } else {
    line >> p.name;
    if (!ParseType(type, p.type))
      throw InputError(path, "PLY property '" + p.name + "' has unknown type '" + type + "'");
  }
  return p;
}

}  // namespace

int PlyTypeSize(PlyType t) {
  switch (t) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 0;
}

int PlyElement::Find(const std::string& property) const {
  for (size_t i = 0; i < properties.size(); ++i)
    if (properties[i].name == property) return static_cast<int>(i);
  return -1;
}

const PlyElement* PlyHeader::Find(const std::string& name) const {
  for (const PlyElement& e : elements)
    if (e.name == name) return &e;
  return nullptr;
}

PlyHeader ParsePlyHeader(const std::string& path, const std::string& data) {
  if (data.compare(0, 4, "ply\n") != 0 && data.compare(0, 5, "ply\r\n") != 0)
    throw InputError(path, "not a PLY file (no 'ply' magic line)");
  const size_t header_end = data.find("end_header");
  if (header_end == std::string::npos || header_end > (1 << 20))
    throw InputError(path, "PLY header has no end_header");
  const size_t line_end = data.find('\n', header_end);
  if (line_end == std::string::npos) throw InputError(path, "PLY header has no line break after end_header");
  PlyHeader h;
  h.body_offset = line_end + 1;
  std::istringstream header(data.substr(0, header_end));
  std::string line, format;
  std::getline(header, line);  // ply
  while (std::getline(header, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      ls >> format;
    } else if (key == "element") {
      PlyElement e;
      std::string count;
      ls >> e.name >> count;
      if (!ParseHeaderCount(count, e.count))
        throw InputError(path, "PLY element '" + e.name + "' has a bad count '" + count + "'");
      h.elements.push_back(e);
    } else if (key == "property") {
      if (h.elements.empty()) throw InputError(path, "PLY property before any element");
      PlyElement& e = h.elements.back();
      const PlyProperty p = ParseProperty(path, ls);
      const bool corners = e.name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index");
      if (p.is_list)  // a face's corner list has at least 3 items; other lists (texcoord, ...) may be empty
        e.list_min_size += PlyTypeSize(p.count_type) + (corners ? 3 * PlyTypeSize(p.type) : 0);
      else
        e.fixed_size += PlyTypeSize(p.type);
      e.properties.push_back(p);
    } else {
      throw InputError(path, "PLY header has an unknown line '" + line.substr(0, 40) + "'");
    }
  }
  if (format == "ascii")
    h.format = PlyFormat::kAscii;
  else if (format == "binary_little_endian")
    h.format = PlyFormat::kBinaryLittleEndian;
  else if (format == "binary_big_endian")
    h.format = PlyFormat::kBinaryBigEndian;
  else
    throw InputError(path, "PLY format '" + format + "' is not ascii or binary");
  return h;
}

}  // namespace surfcap
