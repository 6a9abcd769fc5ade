// core/render/vtp_reader: every .vtp encoding of OpenSim's Geometry folders (written by the
// independent fixture writer of vtp_fixture.h) gives the same points, normals and triangles.
#include "core/render/vtp_reader.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "test_support.h"
#include "vtp_fixture.h"

namespace gaitapp {
namespace {

namespace fs = std::filesystem;
using test::VtpEncoding;

const char* name(VtpEncoding e) {
  switch (e) {
    case VtpEncoding::Ascii: return "ascii";
    case VtpEncoding::Binary: return "binary";
    case VtpEncoding::BinaryOneStream: return "binary_one_stream";
    case VtpEncoding::Zlib: return "zlib";
    case VtpEncoding::ZlibUInt64: return "zlib_uint64";
    case VtpEncoding::AppendedZlib: return "appended_zlib";
    case VtpEncoding::BigEndianBinary: return "big_endian";
  }
  return "?";
}

// The error of reading `text` as a .vtp file ("" if it reads).
std::string errorOf(const std::string& dir, const std::string& text) {
  const std::string path = dir + "/bad.vtp";
  std::ofstream(path) << text;
  try {
    readVtp(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(VtpReader, EveryEncodingGivesTheSameMesh) {
  const std::string dir = test::tempDir("vtp");
  // A box with a pentagon: 8 points, 7 polygons, 15 triangles, unit normals at the corners.
  const test::VtpMesh box = test::boxMesh(0.02f, 0.2f, 0.03f, 0.001f, -0.18f, 0.0f);
  ASSERT_EQ(box.triangles(), 15);
  for (VtpEncoding e : test::allVtpEncodings()) {
    SCOPED_TRACE(name(e));
    const std::string path = dir + "/" + name(e) + ".vtp";
    test::writeVtp(path, box, e);
    const TriangleMesh m = readVtp(path);
    ASSERT_EQ(m.vertices.size(), 8u);
    ASSERT_EQ(m.normals.size(), 8u);
    ASSERT_EQ(m.indices.size(), 3u * 15);
    for (int i = 0; i < 8; ++i)
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(m.vertices[i][k], box.points[3 * i + k]);  // float32 written, float32 read: exact
        EXPECT_NEAR(m.normals[i][k], box.normals[3 * i + k], 1e-6);
      }
    // Fans: quad {0, 2, 3, 1} -> (0 2 3) (0 3 1); the pentagon {0, 1, 3, 7, 6} -> 3 triangles at 0.
    EXPECT_EQ(std::vector<unsigned>(m.indices.begin(), m.indices.begin() + 6), (std::vector<unsigned>{0, 2, 3, 0, 3, 1}));
    EXPECT_EQ(std::vector<unsigned>(m.indices.end() - 9, m.indices.end()),
              (std::vector<unsigned>{0, 1, 3, 0, 3, 7, 0, 7, 6}));
  }
  fs::remove_all(dir);
}

TEST(VtpReader, LargerMeshInSeveralCompressedBlocks) {
  // A 20 x 30 grid of quads (651 points, 1200 triangles), no normals: each array is many
  // 40-byte blocks in the fixture's zlib encodings.
  test::VtpMesh grid;
  const int nx = 21, ny = 31;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) grid.points.insert(grid.points.end(), {0.01f * i, 0.02f * j, 0.001f * i * j});
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) grid.polys.push_back({j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i});
  const std::string dir = test::tempDir("vtp_grid");
  for (VtpEncoding e : test::allVtpEncodings()) {
    SCOPED_TRACE(name(e));
    test::writeVtp(dir + "/g.vtp", grid, e);
    const TriangleMesh m = readVtp(dir + "/g.vtp");
    EXPECT_EQ(m.vertices.size(), 651u);
    EXPECT_TRUE(m.normals.empty());
    EXPECT_EQ(m.indices.size(), 3u * 1200);
    EXPECT_EQ(m.vertices[650][2], grid.points[3 * 650 + 2]);
    EXPECT_EQ(m.indices.back(), static_cast<unsigned>(30 * nx + 19));
  }
  fs::remove_all(dir);
}

TEST(VtpReader, MalformedFilesNameTheirLineAndElement) {
  const std::string dir = test::tempDir("vtp_bad");
  const test::VtpMesh box = test::boxMesh(0.1f, 0.1f, 0.1f);
  const std::string zlib = test::vtpText(box, VtpEncoding::Zlib);
  const std::string ascii = test::vtpText(box, VtpEncoding::Ascii);
  auto expectError = [&](const std::string& text, const std::string& what) {
    const std::string e = errorOf(dir, text);
    EXPECT_NE(e.find("bad.vtp:"), std::string::npos) << e;
    EXPECT_NE(e.find(what), std::string::npos) << "expected '" << what << "' in: " << e;
  };
  // A compressed block whose base64 text lost characters: the Points array does not inflate.
  const size_t points = zlib.find("<Points>");
  const size_t data = zlib.find("\n  ", points) + 3;
  const auto line = std::to_string(std::count(zlib.begin(), zlib.begin() + static_cast<long>(data), '\n'));
  std::string cut = zlib;
  cut.erase(data + 20, 8);
  expectError(cut, ":" + line + ": <DataArray>: compressed block 0 does not inflate");
  // A character outside base64.
  std::string bad = zlib;
  bad[data + 2] = '#';
  expectError(bad, "invalid base64");
  // An unknown compressor, an unsupported raw appended block, an unknown type.
  std::string lz4 = test::replaced(zlib, "vtkZLibDataCompressor", "vtkLZ4DataCompressor");
  expectError(lz4, "compressor 'vtkLZ4DataCompressor' is not supported");
  std::string appended = test::vtpText(box, VtpEncoding::AppendedZlib);
  expectError(test::replaced(appended, "encoding=\"base64\"", "encoding=\"raw\""), "AppendedData encoding 'raw'");
  expectError(test::replaced(zlib, "type=\"Int32\" Name=\"connectivity\"", "type=\"Bit\" Name=\"connectivity\""),
              "unsupported DataArray type 'Bit'");
  // A point index past the points, a point count that disagrees, not PolyData.
  expectError(test::replaced(ascii, "0 2 3 1 ", "0 2 3 8 "), "point index 8 out of range");
  expectError(test::replaced(ascii, "NumberOfPoints=\"8\"", "NumberOfPoints=\"9\""), "Points holds 8");
  expectError(test::replaced(ascii, "type=\"PolyData\"", "type=\"UnstructuredGrid\""), "not a VTK PolyData file");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gaitapp
