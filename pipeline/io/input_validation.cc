#include "pipeline/io/input_validation.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include "pipeline/io/errors.h"
#include "pipeline/io/ply_header.h"

namespace surfcap {
namespace {

constexpr std::int64_t kMaxCount = std::int64_t(1) << 31;

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string Extension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return Lower(path.substr(dot + 1));
}

}  // namespace

bool ParseHeaderCount(const std::string& token, std::int64_t& out) {
  if (token.empty() || token.size() > 12) return false;
  for (char c : token) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  out = std::stoll(token);
  return out < kMaxCount;
}

namespace {

// Non-empty lines in data[from, end).
std::int64_t CountLines(const std::string& data, size_t from) {
  std::int64_t lines = 0;
  bool content = false;
  for (size_t i = from; i < data.size(); ++i) {
    const char c = data[i];
    if (c == '\n') {
      if (content) ++lines;
      content = false;
    } else if (!std::isspace(static_cast<unsigned char>(c))) {
      content = true;
    }
  }
  return lines + (content ? 1 : 0);
}

bool LooksBinary(const std::string& data, size_t limit = 4096) {
  const size_t n = std::min(limit, data.size());
  return std::memchr(data.data(), '\0', n) != nullptr;
}

InputInfo ValidateStl(const std::string& path, const std::string& data) {
  InputInfo info;
  if (data.size() >= 84) {
    std::uint32_t n;
    std::memcpy(&n, data.data() + 80, 4);
    if (84 + 50 * std::uint64_t(n) == data.size()) {
      if (n == 0) throw InputError(path, "binary STL with no triangles");
      // assimp welds NaN vertices into others silently: check every coordinate here.
      for (std::uint32_t t = 0; t < n; ++t) {
        float xyz[9];
        std::memcpy(xyz, data.data() + 84 + 50 * std::uint64_t(t) + 12, sizeof xyz);
        for (float c : xyz) {
          if (!std::isfinite(c)) {
            throw InputError(path, "NaN or infinite coordinates (triangle " + std::to_string(t) + ")");
          }
        }
      }
      info.format = InputFormat::kStlBinary;
      info.has_faces = true;
      info.face_count = n;
      return info;
    }
  }
  size_t start = 0;
  while (start < data.size() && std::isspace(static_cast<unsigned char>(data[start]))) ++start;
  if (data.compare(start, 5, "solid") == 0 && !LooksBinary(data)) {
    std::int64_t facets = 0, vertices = 0;
    std::istringstream in(data);
    std::string token;
    while (in >> token) {
      if (token == "facet") ++facets;
      if (token == "vertex") {
        ++vertices;
        for (int k = 0; k < 3; ++k) {
          std::string number;
          in >> number;
          char* end = nullptr;
          const double c = std::strtod(number.c_str(), &end);
          if (number.empty() || *end != '\0' || !std::isfinite(c)) {
            throw InputError(path, "ASCII STL vertex " + std::to_string(vertices) +
                                       " has a bad or non-finite coordinate '" + number.substr(0, 20) + "'");
          }
        }
      }
    }
    if (facets == 0) throw InputError(path, "ASCII STL with no facets");
    if (vertices != 3 * facets) {
      throw InputError(path, "malformed ASCII STL: " + std::to_string(facets) + " facets but " +
                                 std::to_string(vertices) + " vertices (truncated?)");
    }
    info.format = InputFormat::kStlAscii;
    info.has_faces = true;
    info.face_count = facets;
    return info;
  }
  if (data.size() >= 84) {
    std::uint32_t n;
    std::memcpy(&n, data.data() + 80, 4);
    throw InputError(path, "truncated or malformed binary STL: header declares " + std::to_string(n) +
                               " triangles (" + std::to_string(84 + 50 * std::uint64_t(n)) +
                               " bytes), file has " + std::to_string(data.size()) + " bytes");
  }
  throw InputError(path, "not an STL file (too short for binary, no 'solid' for ASCII)");
}

// The PLY header's info, and a binary body's size checked against the `body_bytes` the file holds after its
// header (an ASCII body's lines are counted by ValidatePly, which has them).
InputInfo PlyHeaderInfo(const std::string& path, const PlyHeader& h, std::int64_t body_bytes) {
  const std::vector<PlyElement>& elements = h.elements;
  InputInfo info;
  info.format = InputFormat::kPly;
  const PlyElement* vertex = nullptr;
  for (const PlyElement& e : elements) {
    if (e.name == "vertex") vertex = &e;
    if (e.name == "face") {
      info.face_count = e.count;
      info.has_faces = e.count > 0;
    }
  }
  if (!vertex) throw InputError(path, "PLY has no vertex element");
  for (const char* axis : {"x", "y", "z"}) {
    if (vertex->Find(axis) < 0 || vertex->properties[vertex->Find(axis)].is_list)
      throw InputError(path, std::string("PLY vertex element has no '") + axis + "' property");
  }
  info.has_normals = vertex->Find("nx") >= 0 || vertex->Find("normal_x") >= 0;
  info.vertex_count = vertex->count;
  if (vertex->count == 0) throw InputError(path, "PLY has no vertices");
  if (h.format != PlyFormat::kAscii) {
    std::int64_t minimum = 0;
    for (const PlyElement& e : elements) minimum += e.count * (e.fixed_size + e.list_min_size);
    if (minimum > body_bytes) {
      throw InputError(path, "truncated binary PLY: header declares at least " + std::to_string(minimum) +
                                 " bytes of data, file has " + std::to_string(body_bytes));
    }
  }
  return info;
}

InputInfo ValidatePly(const std::string& path, const std::string& data) {
  const PlyHeader h = ParsePlyHeader(path, data);
  const InputInfo info = PlyHeaderInfo(path, h, static_cast<std::int64_t>(data.size() - h.body_offset));
  if (h.format == PlyFormat::kAscii) {
    std::int64_t records = 0;
    for (const PlyElement& e : h.elements) records += e.count;
    const std::int64_t lines = CountLines(data, h.body_offset);
    if (lines < records) {
      throw InputError(path, "truncated ASCII PLY: header declares " + std::to_string(records) +
                                 " records, body has " + std::to_string(lines) + " lines");
    }
  }
  return info;
}

namespace {

InputInfo MeshInfo(InputFormat format, std::int64_t vertices, std::int64_t faces) {
  InputInfo info;
  info.format = format;
  info.has_faces = true;
  info.vertex_count = vertices;
  info.face_count = faces;
  return info;
}

}  // namespace

InputInfo ValidateObj(const std::string& path, const std::string& data) {
  if (LooksBinary(data, data.size())) throw InputError(path, "OBJ file contains binary data");
  std::istringstream in(data);
  std::string line;
  std::int64_t v = 0, f = 0, line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.compare(0, 2, "v ") == 0 || line.compare(0, 2, "v\t") == 0) {
      ++v;
    } else if (line.compare(0, 2, "f ") == 0 || line.compare(0, 2, "f\t") == 0) {
      ++f;
      std::istringstream ls(line.substr(2));
      std::string corner;
      int corners = 0;
      while (ls >> corner) {
        ++corners;
        const long long idx = std::atoll(corner.c_str());
        const long long resolved = idx < 0 ? v + idx + 1 : idx;
        if (idx == 0 || resolved < 1 || resolved > v) {
          throw InputError(path, "OBJ line " + std::to_string(line_no) + ": face index " +
                                     corner.substr(0, 20) + " outside the " + std::to_string(v) +
                                     " vertices defined so far");
        }
      }
      if (corners < 3)
        throw InputError(path, "OBJ line " + std::to_string(line_no) + ": face with fewer than 3 corners");
    }
  }
  if (v == 0) throw InputError(path, "OBJ has no vertices");
  if (f == 0) throw InputError(path, "OBJ has no faces (give a point cloud as .xyz, .pcd or .ply)");
  return MeshInfo(InputFormat::kObj, v, f);
}

InputInfo ValidateOff(const std::string& path, const std::string& data) {
  if (LooksBinary(data, data.size()))
    throw InputError(path, "OFF file contains binary data (binary OFF is not supported)");
  std::istringstream in(data);
  std::string magic;
  in >> magic;
  if (magic != "OFF") throw InputError(path, "not an OFF file (first token is not 'OFF')");
  std::string sv, sf, se;
  in >> sv >> sf >> se;
  std::int64_t nv, nf, ne;
  if (!ParseHeaderCount(sv, nv) || !ParseHeaderCount(sf, nf) || !ParseHeaderCount(se, ne))
    throw InputError(path, "OFF header has bad counts");
  if (nv == 0) throw InputError(path, "OFF has no vertices");
  double x;
  for (std::int64_t i = 0; i < 3 * nv; ++i) {
    if (!(in >> x))
      throw InputError(path, "truncated OFF: fewer than the " + std::to_string(nv) + " vertices declared");
  }
  for (std::int64_t i = 0; i < nf; ++i) {
    long long k;
    if (!(in >> k) || k < 3 || k > 1000)
      throw InputError(path, "truncated or malformed OFF face " + std::to_string(i));
    for (long long j = 0; j < k; ++j) {
      long long idx;
      if (!(in >> idx)) throw InputError(path, "truncated OFF face " + std::to_string(i));
      if (idx < 0 || idx >= nv)
        throw InputError(path, "OFF face " + std::to_string(i) + " has vertex index " + std::to_string(idx) +
                                   " out of range");
    }
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');  // optional colour
  }
  if (nf == 0) throw InputError(path, "OFF has no faces");
  return MeshInfo(InputFormat::kOff, nv, nf);
}

InputInfo ValidatePcd(const std::string& path, const std::string& data) {
  std::istringstream in(data);
  std::string line;
  std::map<std::string, std::vector<std::string>> fields;
  size_t consumed = 0;
  bool have_data = false;
  while (std::getline(in, line)) {
    consumed += line.size() + 1;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key, value;
    ls >> key;
    std::vector<std::string> values;
    while (ls >> value) values.push_back(value);
    fields[key] = values;
    if (key == "DATA") {
      have_data = true;
      break;
    }
    if (consumed > (1 << 16)) break;
  }
  if (!have_data) throw InputError(path, "not a PCD file (no DATA line in the header)");
  for (const char* k : {"FIELDS", "SIZE", "TYPE", "POINTS"}) {
    if (fields[k].empty()) throw InputError(path, std::string("PCD header has no ") + k + " line");
  }
  const auto& names = fields["FIELDS"];
  for (const char* axis : {"x", "y", "z"}) {
    if (std::find(names.begin(), names.end(), axis) == names.end())
      throw InputError(path, std::string("PCD has no '") + axis + "' field");
  }
  if (fields["SIZE"].size() != names.size() || fields["TYPE"].size() != names.size() ||
      (!fields["COUNT"].empty() && fields["COUNT"].size() != names.size())) {
    throw InputError(path, "PCD header's FIELDS, SIZE, TYPE and COUNT lines disagree in length");
  }
  std::int64_t points;
  if (!ParseHeaderCount(fields["POINTS"][0], points) || points == 0)
    throw InputError(path, "PCD has no points or a bad POINTS count");
  std::int64_t row = 0;
  for (size_t i = 0; i < names.size(); ++i) {
    std::int64_t s, c = 1;
    if (!ParseHeaderCount(fields["SIZE"][i], s) || (s != 1 && s != 2 && s != 4 && s != 8))
      throw InputError(path, "PCD has a bad SIZE");
    if (!fields["COUNT"].empty() && (!ParseHeaderCount(fields["COUNT"][i], c) || c == 0))
      throw InputError(path, "PCD has a bad COUNT");
    row += s * c;
  }
  const std::string mode = fields["DATA"].empty() ? "" : fields["DATA"][0];
  const std::int64_t available = static_cast<std::int64_t>(data.size()) - static_cast<std::int64_t>(consumed);
  if (mode == "ascii") {
    if (CountLines(data, consumed) < points)
      throw InputError(path, "truncated ASCII PCD: fewer lines than POINTS " + std::to_string(points));
  } else if (mode == "binary") {
    if (available < points * row) {
      throw InputError(path, "truncated binary PCD: " + std::to_string(points) + " points need " +
                                 std::to_string(points * row) + " bytes, file has " +
                                 std::to_string(available));
    }
  } else if (mode == "binary_compressed") {
    if (available < 8) throw InputError(path, "truncated compressed PCD");
    std::uint32_t compressed, uncompressed;
    std::memcpy(&compressed, data.data() + consumed, 4);
    std::memcpy(&uncompressed, data.data() + consumed + 4, 4);
    if (std::int64_t(uncompressed) != points * row || std::int64_t(compressed) > available - 8) {
      throw InputError(path, "corrupt compressed PCD (sizes disagree with the header)");
    }
  } else {
    throw InputError(path, "PCD DATA mode '" + mode + "' is not ascii, binary or binary_compressed");
  }
  InputInfo info;
  info.format = InputFormat::kPcd;
  info.vertex_count = points;
  info.has_normals = std::find(names.begin(), names.end(), "normal_x") != names.end();
  return info;
}

// A BREP's shapes are its last section: "TShapes N", N records each closed by a line ending in '*',
// then the root shape, "+I L" (some writers add lines after it: occt-misc's CrankArm.brep ends
// "+1 0", "0"). OpenCASCADE's BRepTools::Read does not stop on a truncated file (it spun until the
// 60 s limit on every cut tried in tests/cad): refuse one here.
void CheckBrepIsComplete(const std::string& path, const std::string& data) {
  const size_t section = data.rfind("\nTShapes ");
  if (section == std::string::npos) throw InputError(path, "truncated BREP file (no TShapes section)");
  char* end = nullptr;
  const long declared = std::strtol(data.c_str() + section + 9, &end, 10);
  if (end == data.c_str() + section + 9 || declared < 1)
    throw InputError(path, "malformed BREP file (TShapes has no count)");
  long records = 0;
  std::string after_records;  // the first line after the last record
  for (size_t at = data.find('\n', section + 1); at != std::string::npos && at + 1 < data.size();) {
    const size_t next = data.find('\n', at + 1);
    std::string line = data.substr(at + 1, (next == std::string::npos ? data.size() : next) - at - 1);
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    if (!line.empty() && line.back() == '*') {
      ++records;
      after_records.clear();
    } else if (!line.empty() && after_records.empty()) {
      after_records = line;
    }
    at = next;
  }
  const bool root = !after_records.empty() && (after_records[0] == '+' || after_records[0] == '-');
  if (records < declared || !root) {
    throw InputError(path, "truncated or damaged BREP file (" + std::to_string(records) + " of " + std::to_string(declared) +
                               " shapes" + (root ? "" : ", no root shape") + ")");
  }
}

// The CAD formats by their first bytes (OpenCASCADE's readers are not safe on arbitrary bytes: they
// still run in the isolated child). STEP: "ISO-10303-21;" (ISO 10303-21, sec. 5); IGES: 80-column
// records whose first is a Start ('S') or Flag ('F') record; BREP: OpenCASCADE's text header.
InputInfo ValidateCad(const std::string& path, const std::string& data, const std::string& ext) {
  InputInfo info;
  info.has_faces = true;
  size_t start = 0;
  while (start < data.size() && (data[start] == ' ' || data[start] == '\r' || data[start] == '\n')) ++start;
  if (ext == "step" || ext == "stp") {
    if (data.compare(start, 13, "ISO-10303-21;") != 0)
      throw InputError(path, "not a STEP file (it does not start with ISO-10303-21;)");
    if (data.find("END-ISO-10303-21;") == std::string::npos)
      throw InputError(path, "truncated STEP file (no END-ISO-10303-21;)");
    info.format = InputFormat::kStep;
  } else if (ext == "iges" || ext == "igs") {
    const size_t eol = data.find('\n');
    const std::string first = data.substr(0, eol == std::string::npos ? data.size() : eol);
    if (first.size() < 73 || (first[72] != 'S' && first[72] != 'F') || LooksBinary(data, data.size()))
      throw InputError(path, "not an IGES file (no Start record in columns 73-80 of its first line)");
    if (data.find("T      1") == std::string::npos && data.find("T0000001") == std::string::npos)
      throw InputError(path, "truncated IGES file (no Terminate record)");
    info.format = InputFormat::kIges;
  } else {
    if (data.compare(start, 19, "DBRep_DrawableShape") != 0 &&
        data.compare(start, 17, "CASCADE Topology") != 0)
      throw InputError(path, "not an OpenCASCADE BREP file (no 'CASCADE Topology' header)");
    CheckBrepIsComplete(path, data);
    info.format = InputFormat::kBrep;
  }
  return info;
}

}  // namespace

const char* InputFormatName(InputFormat f) {
  switch (f) {
    case InputFormat::kStlBinary:
      return "binary STL";
    case InputFormat::kStlAscii:
      return "ASCII STL";
    case InputFormat::kPly:
      return "PLY";
    case InputFormat::kObj:
      return "OBJ";
    case InputFormat::kOff:
      return "OFF";
    case InputFormat::kPcd:
      return "PCD";
    case InputFormat::kXyz:
      return "XYZ";
    case InputFormat::kStep:
      return "STEP";
    case InputFormat::kIges:
      return "IGES";
    case InputFormat::kBrep:
      return "BREP";
  }
  return "unknown";
}

bool IsCadFileName(const std::string& path) {
  const std::string ext = Extension(path);
  return ext == "step" || ext == "stp" || ext == "iges" || ext == "igs" || ext == "brep";
}

bool IsCadFormat(InputFormat f) {
  return f == InputFormat::kStep || f == InputFormat::kIges || f == InputFormat::kBrep;
}

std::optional<InputInfo> ValidatePlyHead(const std::string& path, const std::string& head,
                                         std::int64_t file_bytes) {
  if (Extension(path) != "ply" || head.empty()) return std::nullopt;
  const PlyHeader h = ParsePlyHeader(path, head);
  return PlyHeaderInfo(path, h, file_bytes - static_cast<std::int64_t>(h.body_offset));
}

InputInfo ValidateInput(const std::string& path, const std::string& data) {
  const std::string ext = Extension(path);
  static const char* kKnown = "stl, ply, obj, off, pcd, xyz, step, stp, iges, igs, brep";
  const bool cad = ext == "step" || ext == "stp" || ext == "iges" || ext == "igs" || ext == "brep";
  if (ext != "stl" && ext != "ply" && ext != "obj" && ext != "off" && ext != "pcd" && ext != "xyz" &&
      ext != "txt" && !cad) {
    throw InputError(path, "unknown extension '" + ext + "' (supported: " + kKnown + ")");
  }
  if (data.empty()) throw InputError(path, "file is empty");
  if (ext == "stl") return ValidateStl(path, data);
  if (ext == "ply") return ValidatePly(path, data);
  if (ext == "obj") return ValidateObj(path, data);
  if (ext == "off") return ValidateOff(path, data);
  if (ext == "pcd") return ValidatePcd(path, data);
  if (cad) return ValidateCad(path, data, ext);
  if (LooksBinary(data, data.size())) throw InputError(path, "XYZ file contains binary data");
  InputInfo info;
  info.format = InputFormat::kXyz;
  return info;
}

}  // namespace surfcap
