#pragma once
// Writes small VTK XML PolyData (.vtp) files in each encoding VTK (and so OpenSim's Geometry
// folders) uses, independently of core/render/vtp_reader.cpp: its own base64 encoder and zlib's
// compress(). Shared by the reader tests and the `gaitapp render --geometry` test.
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace gaitapp::test {

struct VtpMesh {
  std::vector<float> points;               // x y z per point
  std::vector<float> normals;              // x y z per point, or empty
  std::vector<std::vector<long>> polys;    // point indices of each polygon
  int triangles() const {
    int n = 0;
    for (const auto& p : polys) n += static_cast<int>(p.size()) - 2;
    return n;
  }
};

enum class VtpEncoding {
  Ascii,              // format="ascii" (the older OpenSim Geometry files)
  Binary,             // inline base64, header and data encoded as separate streams (VTK)
  BinaryOneStream,    // inline base64, header and data in one stream
  Zlib,               // inline base64, vtkZLibDataCompressor, several blocks per array
  ZlibUInt64,         // the same with header_type="UInt64" and Int64 connectivity/offsets
  AppendedZlib,       // format="appended", <AppendedData encoding="base64">, compressed
  BigEndianBinary,    // byte_order="BigEndian", uncompressed
};

inline const std::vector<VtpEncoding>& allVtpEncodings() {
  static const std::vector<VtpEncoding> all = {VtpEncoding::Ascii,        VtpEncoding::Binary,
                                               VtpEncoding::BinaryOneStream, VtpEncoding::Zlib,
                                               VtpEncoding::ZlibUInt64,   VtpEncoding::AppendedZlib,
                                               VtpEncoding::BigEndianBinary};
  return all;
}

/// A box of half sizes (hx, hy, hz) about (cx, cy, cz): 8 points, 6 quads and one pentagon
/// through five corners (a polygon of more than four points, fanned): 15 triangles.
inline VtpMesh boxMesh(float hx, float hy, float hz, float cx = 0, float cy = 0, float cz = 0) {
  VtpMesh m;
  for (int i = 0; i < 8; ++i) {
    const float x = cx + ((i & 1) ? hx : -hx), y = cy + ((i & 2) ? hy : -hy), z = cz + ((i & 4) ? hz : -hz);
    m.points.insert(m.points.end(), {x, y, z});
    const float n = 1 / std::sqrt(3.0f);
    m.normals.insert(m.normals.end(), {(i & 1) ? n : -n, (i & 2) ? n : -n, (i & 4) ? n : -n});
  }
  m.polys = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 3, 7, 6}};
  return m;
}

namespace vtp_detail {

inline std::string base64(const std::vector<std::uint8_t>& b) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < b.size(); i += 3) {
    const std::uint32_t v = (b[i] << 16) | ((i + 1 < b.size() ? b[i + 1] : 0) << 8) | (i + 2 < b.size() ? b[i + 2] : 0);
    out += abc[(v >> 18) & 63];
    out += abc[(v >> 12) & 63];
    out += i + 1 < b.size() ? abc[(v >> 6) & 63] : '=';
    out += i + 2 < b.size() ? abc[v & 63] : '=';
  }
  return out;
}

inline void put(std::vector<std::uint8_t>& out, std::uint64_t v, int size, bool big) {
  for (int k = 0; k < size; ++k) out.push_back(static_cast<std::uint8_t>(v >> (8 * (big ? size - 1 - k : k))));
}

struct Writer {
  VtpEncoding enc;
  std::string appended;  // base64 of the appended arrays so far

  bool big() const { return enc == VtpEncoding::BigEndianBinary; }
  int header() const { return enc == VtpEncoding::ZlibUInt64 ? 8 : 4; }
  bool zlib() const {
    return enc == VtpEncoding::Zlib || enc == VtpEncoding::ZlibUInt64 || enc == VtpEncoding::AppendedZlib;
  }

  // The encoded text of one array's raw bytes.
  std::string encode(const std::vector<std::uint8_t>& data) const {
    std::vector<std::uint8_t> head;
    if (!zlib()) {
      put(head, data.size(), header(), big());
      if (enc == VtpEncoding::BinaryOneStream) {
        head.insert(head.end(), data.begin(), data.end());
        return base64(head);
      }
      return base64(head) + base64(data);
    }
    const size_t block = 40;  // small, so that every array has several blocks
    std::vector<std::uint8_t> packed;
    std::vector<std::uint64_t> sizes;
    for (size_t at = 0; at < data.size(); at += block) {
      const size_t n = std::min(block, data.size() - at);
      uLongf len = compressBound(n);
      std::vector<std::uint8_t> z(len);
      compress(z.data(), &len, data.data() + at, n);
      packed.insert(packed.end(), z.begin(), z.begin() + len);
      sizes.push_back(len);
    }
    put(head, sizes.size(), header(), false);
    put(head, block, header(), false);
    put(head, data.size() % block, header(), false);
    for (auto s : sizes) put(head, s, header(), false);
    return base64(head) + base64(packed);
  }

  template <typename T>
  std::string array(const std::string& attrs, const std::vector<T>& v, const char* type, int size) {
    std::ostringstream os;
    os << "<DataArray type=\"" << type << "\" " << attrs;
    if (enc == VtpEncoding::Ascii) {
      os << " format=\"ascii\">\n";
      os.precision(9);  // every float32 exactly
      for (const T& x : v) os << x << ' ';
      os << "\n</DataArray>\n";
      return os.str();
    }
    std::vector<std::uint8_t> data;
    for (const T& x : v) {
      std::uint64_t bits = 0;
      if constexpr (std::is_same_v<T, float>) {
        std::uint32_t b;
        std::memcpy(&b, &x, 4);
        bits = b;
      } else {
        bits = static_cast<std::uint64_t>(x);
      }
      put(data, bits, size, big());
    }
    const std::string text = encode(data);
    if (enc == VtpEncoding::AppendedZlib) {
      os << " format=\"appended\" offset=\"" << appended.size() << "\"/>\n";
      appended += text;
    } else {
      os << " format=\"binary\">\n  " << text << "\n</DataArray>\n";
    }
    return os.str();
  }
};

}  // namespace vtp_detail

/// The .vtp text of `m` in encoding `enc`.
inline std::string vtpText(const VtpMesh& m, VtpEncoding enc) {
  vtp_detail::Writer w{enc, ""};
  std::vector<long> conn, offs;
  for (const auto& p : m.polys) {
    conn.insert(conn.end(), p.begin(), p.end());
    offs.push_back(static_cast<long>(conn.size()));
  }
  const bool i64 = enc == VtpEncoding::ZlibUInt64;
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"" << (i64 ? "1.0" : "0.1") << "\" byte_order=\""
     << (w.big() ? "BigEndian" : "LittleEndian") << "\"" << (i64 ? " header_type=\"UInt64\"" : "")
     // Named also by OpenSim's ascii Geometry files, where no array is binary.
     << (w.zlib() || enc == VtpEncoding::Ascii ? " compressor=\"vtkZLibDataCompressor\"" : "")
     << ">\n<PolyData>\n<Piece NumberOfPoints=\"" << m.points.size() / 3
     << "\" NumberOfPolys=\"" << m.polys.size() << "\">\n";
  if (!m.normals.empty())
    os << "<PointData Normals=\"Normals\">\n" << w.array("Name=\"Normals\" NumberOfComponents=\"3\"", m.normals, "Float32", 4)
       << "</PointData>\n";
  os << "<Points>\n" << w.array("NumberOfComponents=\"3\"", m.points, "Float32", 4) << "</Points>\n<Polys>\n"
     << w.array("Name=\"connectivity\"", conn, i64 ? "Int64" : "Int32", i64 ? 8 : 4)
     << w.array("Name=\"offsets\"", offs, i64 ? "Int64" : "Int32", i64 ? 8 : 4) << "</Polys>\n</Piece>\n</PolyData>\n";
  if (enc == VtpEncoding::AppendedZlib) os << "<AppendedData encoding=\"base64\">\n_" << w.appended << "\n</AppendedData>\n";
  os << "</VTKFile>\n";
  return os.str();
}

inline void writeVtp(const std::string& path, const VtpMesh& m, VtpEncoding enc) {
  std::ofstream(path) << vtpText(m, enc);
}

}  // namespace gaitapp::test
