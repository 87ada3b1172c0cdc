// surfcap's own PLY reader (pipeline/io/ply_reader.h): against assimp on the PLY surfcap writes, the same
// mesh in ASCII and both byte orders with polygons, extra elements and properties, clouds with normals,
// and bad bodies refused with the element and record named.
#include "pipeline/io/ply_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <set>
#include <sstream>

#include "../geometry/test_surfaces.h"
#include "geometry/mesh/weld_vertices.h"
#include "pipeline/io/errors.h"
#include "pipeline/io/input_validation.h"
#include "pipeline/io/load_surface.h"
#include "pipeline/io/ply_writer.h"
#include "test_ply.h"

namespace surfcap {
namespace {

// A small mesh: a 3 x 3 grid of quads (16 vertices), one of them split into two triangles.
struct Polygons {
  std::vector<Eigen::Vector3d> vertices;  // mm
  std::vector<std::vector<int>> faces;
};

Polygons Grid() {
  Polygons g;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) g.vertices.emplace_back(10.0 * i, 10.0 * j, 0.25 * i * j - 1.5);
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      const int a = 4 * j + i, b = a + 1, c = a + 5, d = a + 4;
      if (i == 1 && j == 1) {
        g.faces.push_back({a, b, c});
        g.faces.push_back({a, c, d});
      } else {
        g.faces.push_back({a, b, c, d});
      }
    }
  }
  return g;
}

template <typename T>
void Put(std::string& out, T v, bool big_endian) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big_endian) std::reverse(b, b + sizeof(T));
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

// The grid as a PLY file in `format`, with properties and an element the reader must skip: a colour
// per vertex, a texture-coordinate list and a flag per face (before and after the indices), and an
// edge element between them.
std::string GridPly(const Polygons& g, const std::string& format) {
  std::ostringstream h;
  h << "ply\nformat " << format << " 1.0\ncomment made by the test\n"
    << "element vertex " << g.vertices.size()
    << "\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\n"
    << "element edge 2\nproperty int vertex1\nproperty int vertex2\n"
    << "element face " << g.faces.size()
    << "\nproperty list uchar float texcoord\nproperty list uchar int vertex_indices\nproperty short flags\n"
    << "end_header\n";
  std::string out = h.str();
  const bool big = format == "binary_big_endian";
  if (format == "ascii") {
    std::ostringstream b;
    b.precision(17);
    for (const Eigen::Vector3d& v : g.vertices) b << v.x() << " " << v.y() << " " << v.z() << " 200\n";
    b << "0 1\n1 2\n";
    for (const auto& f : g.faces) {
      b << "2 0.5 0.25 " << f.size();
      for (int c : f) b << " " << c;
      b << " -3\n";
    }
    return out + b.str();
  }
  for (const Eigen::Vector3d& v : g.vertices) {
    for (int a = 0; a < 3; ++a) Put<double>(out, v[a], big);
    Put<std::uint8_t>(out, 200, big);
  }
  for (int e = 0; e < 2; ++e) {
    Put<std::int32_t>(out, e, big);
    Put<std::int32_t>(out, e + 1, big);
  }
  for (const auto& f : g.faces) {
    Put<std::uint8_t>(out, 2, big);
    Put<float>(out, 0.5f, big);
    Put<float>(out, 0.25f, big);
    Put<std::uint8_t>(out, static_cast<std::uint8_t>(f.size()), big);
    for (int c : f) Put<std::int32_t>(out, c, big);
    Put<std::int16_t>(out, -3, big);
  }
  return out;
}

TEST(PlyReader, AsciiAndBothByteOrdersGiveTheFilesMeshInItsOrder) {
  const Polygons g = Grid();
  for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    const std::string data = GridPly(g, format);
    ASSERT_NO_THROW(ValidateInput("grid.ply", data)) << format;
    const PlyHeader header = ParsePlyHeader("grid.ply", data);
    ASSERT_TRUE(PlyReaderTakes(header));
    int dropped = -1;
    const SurfaceSamples s = ReadPly("grid.ply", data, 1e-3, &dropped);
    EXPECT_EQ(dropped, 0);
    ASSERT_EQ(s.VertexCount(), 16) << format;
    for (int v = 0; v < 16; ++v) EXPECT_EQ(s.positions_m[v], g.vertices[v] * 1e-3) << format << " vertex " << v;
    // 8 quads as fans from their first corner, and the two triangles: 18 triangles in file order.
    std::vector<std::array<int, 3>> expected;
    for (const auto& f : g.faces)
      for (size_t c = 1; c + 1 < f.size(); ++c) expected.push_back({f[0], f[c], f[c + 1]});
    EXPECT_EQ(s.faces, expected) << format;
    EXPECT_TRUE(s.normals.empty()) << format;  // a mesh: no normals (none in the file either)
  }
}

// surfcap's own output PLY (float positions, normals, colours, quality) of WP2's top: the same triangles
// as assimp reads (with its weld), the vertices in the file's order.
TEST(PlyReader, AgreesWithAssimpOnTheMapsSurfcapWrites) {
  const SurfaceSamples patch = test::SampleHeightField(test::WorkpieceTop(Workpiece::kWp2), 0.06, 61, true);
  PlyMesh ply = test::AsPlyMesh(patch, true);
  ply.extra.push_back({"feed", std::vector<float>(patch.positions_m.size(), 0.25f)});
  const std::string data = EncodePly(ply);
  const InputInfo info = ValidateInput("wp2.ply", data);
  const SurfaceSamples own = ReadPly("wp2.ply", data, 1.0);
  ASSERT_EQ(own.VertexCount(), patch.VertexCount());
  for (int v = 0; v < own.VertexCount(); ++v) ASSERT_EQ(own.positions_m[v], ply.positions[v].cast<double>()) << v;
  EXPECT_EQ(own.faces, patch.faces);
  SurfaceSamples theirs = LoadMeshWithAssimp("wp2.ply", data, info, 1.0);
  WeldIdenticalVertices(theirs);
  using Corner = std::array<double, 3>;
  auto faces = [](const SurfaceSamples& s) {
    std::set<std::array<Corner, 3>> out;
    for (const auto& f : s.faces) {
      std::array<Corner, 3> c;
      for (int k = 0; k < 3; ++k) c[k] = {s.positions_m[f[k]].x(), s.positions_m[f[k]].y(), s.positions_m[f[k]].z()};
      while (!(c[0] <= c[1] && c[0] <= c[2])) std::rotate(c.begin(), c.begin() + 1, c.end());
      out.insert(c);
    }
    return out;
  };
  EXPECT_EQ(theirs.VertexCount(), own.VertexCount());
  EXPECT_TRUE(faces(own) == faces(theirs));
}

TEST(PlyReader, CloudsKeepTheirNormalsUnderEitherName) {
  for (const std::string names : {"nx ny nz", "normal_x normal_y normal_z"}) {
    std::istringstream n(names);
    std::string a, b, c;
    n >> a >> b >> c;
    const std::string data = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                             "property float z\nproperty float " + a + "\nproperty float " + b +
                             "\nproperty float " + c + "\nend_header\n1 2 3 0 0 1\n4 5 6 0 1 0\n";
    const SurfaceSamples s = ReadPly("c.ply", data, 1.0);
    ASSERT_EQ(s.VertexCount(), 2) << names;
    EXPECT_TRUE(s.faces.empty());
    ASSERT_EQ(s.normals.size(), 2u) << names;
    EXPECT_EQ(s.normals[1], Eigen::Vector3d(0, 1, 0));
    EXPECT_EQ(s.positions_m[1], Eigen::Vector3d(4, 5, 6));
  }
}

std::string ErrorOf(const std::string& data) {
  try {
    ReadPly("bad.ply", data, 1.0);
  } catch (const SurfcapError& e) {
    EXPECT_EQ(e.code(), kExitBadInput);
    return e.what();
  }
  return "no error";
}

TEST(PlyReader, BadBodiesNameTheElementAndTheRecord) {
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_NE(ErrorOf(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n").find("element 'face' record 0 of 1: a face names vertex 3; the file has 3"),
            std::string::npos);
  EXPECT_NE(ErrorOf(head + "0 0 0\n1 0 zero\n0 1 0\n3 0 1 2\n").find("element 'vertex' record 1 of 3: 'zero' is not a number"),
            std::string::npos);
  EXPECT_NE(ErrorOf(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n").find("the file ends inside it"), std::string::npos);
  EXPECT_NE(ErrorOf(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n").find("not a whole number"), std::string::npos);
  // A binary body whose face list runs past the end (the size check only knows 3 corners per face).
  std::string binary =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  binary += std::string(36, '\0');
  binary += '\x05';
  binary += std::string(12, '\0');
  EXPECT_NE(ErrorOf(binary).find("binary PLY, element 'face' record 0 of 1: the file ends inside it"),
            std::string::npos);
  // A face of two corners is no surface: left out and counted.
  int dropped = 0;
  const SurfaceSamples s = ReadPly(
      "two.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n3 0 1 2\n",
      1.0, &dropped);
  EXPECT_EQ(dropped, 1);
  EXPECT_EQ(s.faces.size(), 1u);
}

TEST(PlyReader, FacesWithoutIntegerIndicesGoToAssimp) {
  const std::string data =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar float vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_FALSE(PlyReaderTakes(ParsePlyHeader("f.ply", data)));
}

}  // namespace
}  // namespace surfcap
