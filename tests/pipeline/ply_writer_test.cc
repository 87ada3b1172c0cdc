#include "pipeline/io/ply_writer.h"

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

namespace surfcap {
namespace {

// n vertices with distinct values in every property, one extra float, and n - 2 faces.
PlyMesh TestMesh(int n) {
  PlyMesh m;
  for (int i = 0; i < n; ++i) {
    m.positions.emplace_back(i, 0.5f * i, -0.25f * i);
    m.normals.emplace_back(0, 0, i % 2 ? 1 : -1);
    m.colours.push_back(
        {static_cast<unsigned char>(i % 256), 7, static_cast<unsigned char>(255 - i % 256), 255});
    m.quality.push_back(1.5f * i);
  }
  m.extra.push_back({"sigma", std::vector<float>(n)});
  for (int i = 0; i < n; ++i) m.extra[0].second[i] = -3.0f * i;
  for (int i = 0; i + 2 < n; ++i) m.faces.push_back({i, i + 1, i + 2});
  m.comments = {"a test mesh", "second comment"};
  return m;
}

template <typename T>
T At(const std::string& s, size_t offset) {
  T v;
  std::memcpy(&v, s.data() + offset, sizeof v);
  return v;
}

// Reads the file back independently of the writer: the header's declarations, then every record at
// its offset.
TEST(PlyWriter, RecordsAreWhereTheHeaderSays) {
  const PlyMesh m = TestMesh(1000);
  const std::string file = EncodePly(m);
  const size_t end = file.find("end_header\n");
  ASSERT_NE(end, std::string::npos);
  const std::string header = file.substr(0, end + 11);
  EXPECT_EQ(
      header.rfind("ply\nformat binary_little_endian 1.0\ncomment a test mesh\ncomment second comment\n", 0),
      0u);
  EXPECT_NE(header.find("element vertex 1000\n"), std::string::npos);
  EXPECT_NE(header.find("property float quality\nproperty float sigma\nelement face 998\n"),
            std::string::npos);
  const size_t record = 4 * 7 + 4 + 4;  // xyz, normal, rgba, quality, sigma
  ASSERT_EQ(file.size(), header.size() + 1000 * record + 998 * 13);
  for (int i = 0; i < 1000; ++i) {
    const size_t at = header.size() + i * record;
    EXPECT_EQ(At<float>(file, at), m.positions[i].x());
    EXPECT_EQ(At<float>(file, at + 8), m.positions[i].z());
    EXPECT_EQ(At<float>(file, at + 20), m.normals[i].z());
    EXPECT_EQ(static_cast<unsigned char>(file[at + 24]), m.colours[i][0]);
    EXPECT_EQ(static_cast<unsigned char>(file[at + 26]), m.colours[i][2]);
    EXPECT_EQ(At<float>(file, at + 28), m.quality[i]);
    EXPECT_EQ(At<float>(file, at + 32), m.extra[0].second[i]);
  }
  for (int f = 0; f < 998; ++f) {
    const size_t at = header.size() + 1000 * record + f * 13;
    EXPECT_EQ(file[at], 3);
    EXPECT_EQ(At<int>(file, at + 1), f);
    EXPECT_EQ(At<int>(file, at + 9), f + 2);
  }
}

// Piece by piece, whatever the piece size, the same bytes; each piece holds whole records and is no
// longer than asked (but at least one record).
TEST(PlyWriter, PiecesMakeTheSameFile) {
  const PlyMesh m = TestMesh(5000);
  const std::string whole = EncodePly(m);
  for (size_t piece_bytes : {1, 13, 36, 100, 4096, 1 << 20}) {
    PlyPieces pieces(m, piece_bytes);
    EXPECT_EQ(pieces.FileBytes(), whole.size());
    std::string joined, piece;
    int count = 0;
    while (pieces.Next(piece)) {
      if (count++ > 0) {
        EXPECT_LE(piece.size(), std::max<size_t>(piece_bytes, 36)) << piece_bytes;
        EXPECT_TRUE(piece.size() % 36 == 0 || piece.size() % 13 == 0) << piece_bytes;
      }
      joined += piece;
    }
    EXPECT_EQ(joined, whole) << piece_bytes;
    EXPECT_FALSE(pieces.Next(piece));  // stays at the end
  }
  PlyMesh cloud = TestMesh(10);
  cloud.faces.clear();
  EXPECT_NE(EncodePly(cloud).find("element face 0\n"), std::string::npos);
}

TEST(PlyWriter, InconsistentMeshesAreRefused) {
  PlyMesh m = TestMesh(10);
  m.quality.pop_back();
  EXPECT_THROW(PlyPieces{m}, std::invalid_argument);
  m = TestMesh(10);
  m.faces.push_back({0, 1, 10});
  EXPECT_THROW(EncodePly(m), std::invalid_argument);
  m = TestMesh(10);
  m.extra[0].second.resize(3);
  EXPECT_THROW(EncodePly(m), std::invalid_argument);
}

}  // namespace
}  // namespace surfcap
