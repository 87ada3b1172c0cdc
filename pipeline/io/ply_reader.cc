#include "pipeline/io/ply_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "pipeline/io/errors.h"

namespace surfcap {
namespace {

bool IsInteger(PlyType t) { return t != PlyType::kFloat32 && t != PlyType::kFloat64; }

// The face element's list of corner indices, or -1.
int IndexList(const PlyElement& face) {
  for (const char* name : {"vertex_indices", "vertex_index"}) {
    const int k = face.Find(name);
    if (k >= 0 && face.properties[k].is_list && IsInteger(face.properties[k].type)) return k;
  }
  return -1;
}

template <typename T>
T ByteSwapped(T v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  std::reverse(b, b + sizeof(T));
  std::memcpy(&v, b, sizeof(T));
  return v;
}

// The body, read value by value, every read bounds-checked; errors name the element and the record.
class Body {
 public:
  Body(const std::string& path, const std::string& data, const PlyHeader& header)
      : path_(path), data_(data), pos_(header.body_offset), format_(header.format) {}

  void At(const PlyElement& element, std::int64_t record) {
    element_ = &element;
    record_ = record;
  }
  double Number(PlyType t) { return format_ == PlyFormat::kAscii ? AsciiNumber() : BinaryNumber(t); }
  // A list length or an index: a whole number in [0, 2^31).
  std::int64_t Count(PlyType t) {
    const double v = Number(t);
    if (!(v >= 0 && v < 2147483648.0) || v != std::floor(v))
      Fail("a list length or index is " + std::to_string(v) + " (not a whole number >= 0)");
    return static_cast<std::int64_t>(v);
  }
  void Skip(const PlyProperty& p) {
    if (!p.is_list) {
      Number(p.type);
      return;
    }
    const std::int64_t n = Count(p.count_type);
    if (format_ != PlyFormat::kAscii) {
      const std::uint64_t bytes = static_cast<std::uint64_t>(n) * PlyTypeSize(p.type);
      if (bytes > data_.size() - pos_) Fail("the file ends inside it");
      pos_ += bytes;
      return;
    }
    for (std::int64_t i = 0; i < n; ++i) Number(p.type);
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError(path_, std::string(format_ == PlyFormat::kAscii ? "ASCII" : "binary") + " PLY, element '" +
                                element_->name + "' record " + std::to_string(record_) + " of " +
                                std::to_string(element_->count) + ": " + what);
  }

 private:
  template <typename T>
  double Raw() {
    if (data_.size() - pos_ < sizeof(T)) Fail("the file ends inside it");
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    const bool big_endian_host = __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;
    if ((format_ == PlyFormat::kBinaryBigEndian) != big_endian_host) v = ByteSwapped(v);
    return static_cast<double>(v);
  }
  double BinaryNumber(PlyType t) {
    switch (t) {
      case PlyType::kInt8:
        return Raw<std::int8_t>();
      case PlyType::kUint8:
        return Raw<std::uint8_t>();
      case PlyType::kInt16:
        return Raw<std::int16_t>();
      case PlyType::kUint16:
        return Raw<std::uint16_t>();
      case PlyType::kInt32:
        return Raw<std::int32_t>();
      case PlyType::kUint32:
        return Raw<std::uint32_t>();
      case PlyType::kFloat32:
        return Raw<float>();
      case PlyType::kFloat64:
        return Raw<double>();
    }
    return 0;
  }
  double AsciiNumber() {
    const char* p = data_.data() + pos_;
    const char* end = data_.data() + data_.size();
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) ++p;
    const char* start = p;
    while (p < end && *p != ' ' && *p != '\t' && *p != '\r' && *p != '\n') ++p;
    pos_ = p - data_.data();
    if (start == p) Fail("the file ends inside it");
    if (*start == '+') ++start;  // from_chars takes no '+'
    double v = 0;
    const auto [last, error] = std::from_chars(start, p, v);
    if (error != std::errc() || last != p) Fail("'" + std::string(start, std::min<size_t>(p - start, 30)) + "' is not a number");
    return v;
  }

  const std::string& path_;
  const std::string& data_;
  size_t pos_;
  PlyFormat format_;
  const PlyElement* element_ = nullptr;
  std::int64_t record_ = 0;
};

void ReadVertices(Body& body, const PlyElement& e, double scale, SurfaceSamples& s) {
  const int ix = e.Find("x"), iy = e.Find("y"), iz = e.Find("z");
  int in[3] = {e.Find("nx"), e.Find("ny"), e.Find("nz")};
  if (in[0] < 0) in[0] = e.Find("normal_x"), in[1] = e.Find("normal_y"), in[2] = e.Find("normal_z");
  const bool normals = in[0] >= 0 && in[1] >= 0 && in[2] >= 0;
  s.positions_m.reserve(e.count);
  if (normals) s.normals.reserve(e.count);
  for (std::int64_t r = 0; r < e.count; ++r) {
    body.At(e, r);
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
    for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
      const PlyProperty& prop = e.properties[k];
      if (prop.is_list) {
        body.Skip(prop);
        continue;
      }
      const double v = body.Number(prop.type);
      if (k == ix) p.x() = v;
      if (k == iy) p.y() = v;
      if (k == iz) p.z() = v;
      for (int a = 0; a < 3; ++a)
        if (k == in[a]) n[a] = v;
    }
    s.positions_m.push_back(p * scale);
    if (normals) s.normals.push_back(n);
  }
}

void ReadFaces(Body& body, const PlyElement& e, std::int64_t vertex_count, SurfaceSamples& s,
               int& dropped) {
  const int list = IndexList(e);
  s.faces.reserve(e.count);
  std::vector<int> corners;
  for (std::int64_t r = 0; r < e.count; ++r) {
    body.At(e, r);
    for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
      const PlyProperty& prop = e.properties[k];
      if (k != list) {
        body.Skip(prop);
        continue;
      }
      corners.resize(body.Count(prop.count_type));
      for (int& c : corners) {
        const std::int64_t index = body.Count(prop.type);
        if (index >= vertex_count)
          body.Fail("a face names vertex " + std::to_string(index) + "; the file has " +
                    std::to_string(vertex_count));
        c = static_cast<int>(index);
      }
      if (corners.size() < 3) ++dropped;  // a point or a line: no surface
      for (size_t c = 1; c + 1 < corners.size(); ++c) s.faces.push_back({corners[0], corners[c], corners[c + 1]});
    }
  }
}

}  // namespace

bool PlyReaderTakes(const PlyHeader& header) {
  const PlyElement* face = header.Find("face");
  return header.Find("vertex") && (!face || face->count == 0 || IndexList(*face) >= 0);
}

SurfaceSamples ReadPly(const std::string& path, const std::string& data, double metres_per_unit,
                       int* dropped_faces) {
  const PlyHeader header = ParsePlyHeader(path, data);
  const PlyElement* vertex = header.Find("vertex");
  if (!vertex || !PlyReaderTakes(header)) throw InputError(path, "PLY without vertices or face indices");
  Body body(path, data, header);
  SurfaceSamples s;
  int dropped = 0;
  for (const PlyElement& e : header.elements) {
    if (&e == vertex) {
      ReadVertices(body, e, metres_per_unit, s);
    } else if (e.name == "face") {
      ReadFaces(body, e, vertex->count, s, dropped);
    } else {
      for (std::int64_t r = 0; r < e.count; ++r) {
        body.At(e, r);
        for (const PlyProperty& p : e.properties) body.Skip(p);
      }
    }
  }
  if (!s.faces.empty()) s.normals.clear();  // a mesh's orientation comes from its faces (as with assimp)
  if (dropped_faces) *dropped_faces = dropped;
  return s;
}

std::vector<double> ReadPlyVertexProperty(const std::string& path, const std::string& data,
                                          const std::string& name) {
  const PlyHeader header = ParsePlyHeader(path, data);
  const PlyElement* vertex = header.Find("vertex");
  const int wanted = vertex ? vertex->Find(name) : -1;
  if (wanted < 0 || vertex->properties[wanted].is_list)
    throw InputError(path, "PLY vertices have no property '" + name + "'");
  Body body(path, data, header);
  std::vector<double> values;
  values.reserve(vertex->count);
  for (const PlyElement& e : header.elements) {
    for (std::int64_t r = 0; r < e.count; ++r) {
      body.At(e, r);
      for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
        if (&e == vertex && k == wanted)
          values.push_back(body.Number(e.properties[k].type));
        else
          body.Skip(e.properties[k]);
      }
    }
    if (&e == vertex) break;  // what follows the vertices is not needed
  }
  return values;
}

}  // namespace surfcap
