#include "core/render/vtp_reader.h"

#include <cstdint>
#include <cstring>
#include <sstream>

#include <tinyxml2.h>
#include <zlib.h>
extern "C" {
#include <libavutil/base64.h>
}

#include "core/common/error.h"
#include "core/io/xml_util.h"

namespace gaitapp {

namespace {

using tinyxml2::XMLElement;
using Bytes = std::vector<std::uint8_t>;

// What the <VTKFile> root says about every binary array of the file.
struct VtpFile {
  std::string path;
  bool bigEndian = false;
  int headerBytes = 4;           // header_type UInt32 (VTK's default) or UInt64
  bool zlib = false;             // compressor="vtkZLibDataCompressor"
  std::string compressor;        // as written, for the error of an unsupported one
  const XMLElement* appended = nullptr;  // <AppendedData encoding="base64">, if any
  std::string appendedText;      // its base64 text after the '_' marker, whitespace removed
};

[[noreturn]] void fail(const VtpFile& f, const XMLElement* e, const std::string& msg) {
  throw InputError(xml::locOf(f.path, e), msg);
}

std::string attr(const XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? v : "";
}

std::string withoutSpaces(const char* s) {
  std::string out;
  for (; s && *s; ++s)
    if (!std::isspace(static_cast<unsigned char>(*s))) out += *s;
  return out;
}

// Base64 text to bytes. VTK encodes a binary array's header and its data as separate base64
// streams written one after the other, so padding ('=') may end a group in the middle: the
// text is decoded stream by stream (libavutil's decoder stops at the padding).
Bytes decodeBase64(const VtpFile& f, const XMLElement* e, const std::string& text) {
  Bytes out;
  size_t begin = 0;
  while (begin < text.size()) {
    size_t end = begin;
    while (end < text.size()) {  // to the end of the group that holds padding, or of the text
      const size_t group = std::min(end + 4, text.size());
      const bool padded = text.find('=', end) < group;
      end = group;
      if (padded) break;
    }
    const std::string stream = text.substr(begin, end - begin);
    const size_t at = out.size();
    out.resize(at + AV_BASE64_DECODE_SIZE(stream.size()) + 3);
    const int n = av_base64_decode(out.data() + at, stream.c_str(), static_cast<int>(out.size() - at));
    if (n < 0 || (n == 0 && !stream.empty()))
      fail(f, e, "invalid base64 data at character " + std::to_string(begin) + " of the array");
    out.resize(at + static_cast<size_t>(n));
    begin = end;
  }
  return out;
}

// An unsigned integer of `size` bytes at bytes[at] in the file's byte order.
std::uint64_t readUnsigned(const VtpFile& f, const Bytes& bytes, size_t at, int size) {
  std::uint64_t v = 0;
  for (int k = 0; k < size; ++k) {
    const int shift = 8 * (f.bigEndian ? size - 1 - k : k);
    v |= static_cast<std::uint64_t>(bytes[at + k]) << shift;
  }
  return v;
}

// The raw array bytes of a binary stream (header + data). Uncompressed: [byte count][data].
// zlib: [blocks][block size][last block size (0: full)][compressed size of each block][blocks].
// `used` returns how many bytes of `bytes` the array occupies.
Bytes unpack(const VtpFile& f, const XMLElement* e, const Bytes& bytes, size_t& used) {
  const int h = f.headerBytes;
  auto word = [&](size_t i) {
    if ((i + 1) * h > bytes.size()) fail(f, e, "binary array header cut short (" + std::to_string(bytes.size()) + " bytes)");
    return readUnsigned(f, bytes, i * h, h);
  };
  if (!f.zlib) {
    const std::uint64_t n = word(0);
    if (n > bytes.size() - h)
      fail(f, e, "binary array says " + std::to_string(n) + " bytes, holds " + std::to_string(bytes.size() - h));
    used = h + n;
    return Bytes(bytes.begin() + h, bytes.begin() + h + static_cast<std::ptrdiff_t>(n));
  }
  const std::uint64_t blocks = word(0), blockSize = word(1), lastSize = word(2);
  if (blocks > bytes.size() / h) fail(f, e, "compressed array header names " + std::to_string(blocks) + " blocks");
  size_t at = (3 + blocks) * h;
  Bytes out;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t packed = word(3 + b);
    const std::uint64_t size = (b + 1 == blocks && lastSize != 0) ? lastSize : blockSize;
    if (packed > bytes.size() - std::min(at, bytes.size()))
      fail(f, e, "compressed block " + std::to_string(b) + " cut short");
    const size_t o = out.size();
    out.resize(o + size);
    uLongf got = static_cast<uLongf>(size);
    const int z = uncompress(out.data() + o, &got, bytes.data() + at, static_cast<uLong>(packed));
    if (z != Z_OK || got != size)
      fail(f, e, "compressed block " + std::to_string(b) + " does not inflate to " + std::to_string(size) +
                     " bytes (zlib: " + (zError(z) ? zError(z) : "?") + ")");
    at += packed;
  }
  used = at;
  return out;
}

// Values of `raw` as doubles, by the DataArray's type.
std::vector<double> convert(const VtpFile& f, const XMLElement* e, const Bytes& raw) {
  const std::string type = attr(e, "type");
  struct Kind { const char* name; int size; bool isFloat, isSigned; };
  static const Kind kinds[] = {{"Float32", 4, true, true},  {"Float64", 8, true, true},  {"Int8", 1, false, true},
                               {"UInt8", 1, false, false},  {"Int16", 2, false, true},   {"UInt16", 2, false, false},
                               {"Int32", 4, false, true},   {"UInt32", 4, false, false}, {"Int64", 8, false, true},
                               {"UInt64", 8, false, false}};
  const Kind* k = nullptr;
  for (const Kind& c : kinds)
    if (type == c.name) k = &c;
  if (!k) fail(f, e, "unsupported DataArray type '" + type + "'");
  if (raw.size() % k->size) fail(f, e, std::to_string(raw.size()) + " bytes is not a whole number of " + type + " values");
  std::vector<double> v(raw.size() / k->size);
  for (size_t i = 0; i < v.size(); ++i) {
    const std::uint64_t u = readUnsigned(f, raw, i * k->size, k->size);
    if (k->isFloat && k->size == 4) {
      const auto bits = static_cast<std::uint32_t>(u);
      float x;
      std::memcpy(&x, &bits, 4);
      v[i] = x;
    } else if (k->isFloat) {
      double x;
      std::memcpy(&x, &u, 8);
      v[i] = x;
    } else if (k->isSigned && k->size < 8) {
      const std::uint64_t sign = std::uint64_t{1} << (8 * k->size - 1);
      v[i] = static_cast<double>(static_cast<std::int64_t>((u ^ sign) - sign));
    } else {
      v[i] = k->isSigned ? static_cast<double>(static_cast<std::int64_t>(u)) : static_cast<double>(u);
    }
  }
  return v;
}

// The numbers of a <DataArray> in any of its formats.
std::vector<double> readArray(const VtpFile& f, const XMLElement* e) {
  const std::string format = attr(e, "format");
  if (format == "ascii") {
    std::vector<double> v;
    std::istringstream in(e->GetText() ? e->GetText() : "");
    double x;
    while (in >> x) v.push_back(x);
    if (!in.eof()) fail(f, e, "not a number in the ascii array after " + std::to_string(v.size()) + " values");
    return v;
  }
  if ((format == "binary" || format == "appended") && !f.compressor.empty() && !f.zlib)
    fail(f, e, "compressor '" + f.compressor + "' is not supported (vtkZLibDataCompressor or none)");
  size_t used = 0;
  if (format == "binary") return convert(f, e, unpack(f, e, decodeBase64(f, e, withoutSpaces(e->GetText())), used));
  if (format == "appended") {
    if (!f.appended) fail(f, e, "format=\"appended\" but the file has no <AppendedData encoding=\"base64\">");
    const std::string offset = attr(e, "offset");
    char* end = nullptr;
    const unsigned long long at = std::strtoull(offset.c_str(), &end, 10);
    if (offset.empty() || *end || at >= f.appendedText.size())
      fail(f, e, "offset '" + offset + "' is not inside the appended data (" + std::to_string(f.appendedText.size()) + " characters)");
    return convert(f, e, unpack(f, e, decodeBase64(f, e, f.appendedText.substr(at)), used));
  }
  fail(f, e, "format must be ascii, binary or appended, got '" + format + "'");
}

const XMLElement* namedArray(const XMLElement* parent, const char* name) {
  if (!parent) return nullptr;
  for (auto* a = parent->FirstChildElement("DataArray"); a; a = a->NextSiblingElement("DataArray")) {
    const char* n = a->Attribute("Name");
    if (!name || (n && std::string(n) == name)) return a;
  }
  return nullptr;
}

VtpFile readHeader(const std::string& path, const XMLElement* root) {
  VtpFile f;
  f.path = path;
  if (std::string(root->Name()) != "VTKFile" || attr(root, "type") != "PolyData")
    fail(f, root, "not a VTK PolyData file (root must be <VTKFile type=\"PolyData\">)");
  const std::string order = attr(root, "byte_order"), header = attr(root, "header_type");
  if (!order.empty() && order != "LittleEndian" && order != "BigEndian") fail(f, root, "byte_order '" + order + "'");
  f.bigEndian = order == "BigEndian";
  if (!header.empty() && header != "UInt32" && header != "UInt64") fail(f, root, "header_type '" + header + "'");
  f.headerBytes = header == "UInt64" ? 8 : 4;
  f.compressor = attr(root, "compressor");
  f.zlib = f.compressor == "vtkZLibDataCompressor";
  if ((f.appended = root->FirstChildElement("AppendedData"))) {
    if (attr(f.appended, "encoding") != "base64")
      fail(f, f.appended, "AppendedData encoding '" + attr(f.appended, "encoding") +
                              "' is not supported (base64; raw appended data is not XML text)");
    f.appendedText = withoutSpaces(f.appended->GetText());
    if (f.appendedText.empty() || f.appendedText[0] != '_') fail(f, f.appended, "appended data must start with '_'");
    f.appendedText.erase(0, 1);
  }
  return f;
}

}  // namespace

TriangleMesh readVtp(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw InputError(SourceLoc{path, doc.ErrorLineNum(), ""}, std::string("cannot read mesh: ") + doc.ErrorStr());
  const VtpFile f = readHeader(path, doc.RootElement());
  const auto* poly = doc.RootElement()->FirstChildElement("PolyData");
  const auto* piece = poly ? poly->FirstChildElement("Piece") : nullptr;
  if (!piece) fail(f, doc.RootElement(), "no PolyData/Piece element");
  const auto* pointsArray = namedArray(piece->FirstChildElement("Points"), nullptr);
  const auto* polys = piece->FirstChildElement("Polys");
  const auto* conn = namedArray(polys, "connectivity");
  const auto* offs = namedArray(polys, "offsets");
  if (!pointsArray || !conn || !offs) fail(f, piece, "needs Points and Polys (connectivity, offsets)");
  TriangleMesh mesh;
  const auto p = readArray(f, pointsArray);
  if (p.size() % 3) fail(f, pointsArray, std::to_string(p.size()) + " point coordinates is not a multiple of 3");
  for (size_t i = 0; i + 2 < p.size(); i += 3) mesh.vertices.emplace_back(p[i], p[i + 1], p[i + 2]);
  const char* declared = piece->Attribute("NumberOfPoints");
  if (declared && std::to_string(mesh.vertices.size()) != declared)
    fail(f, piece, "NumberOfPoints=\"" + std::string(declared) + "\" but Points holds " + std::to_string(mesh.vertices.size()));
  if (const auto* na = namedArray(piece->FirstChildElement("PointData"), "Normals")) {
    const auto n = readArray(f, na);
    if (n.size() == p.size())
      for (size_t i = 0; i + 2 < n.size(); i += 3)
        mesh.normals.emplace_back(Eigen::Vector3f(n[i], n[i + 1], n[i + 2]).normalized());
  }
  // Polygons, fan-triangulated.
  const auto c = readArray(f, conn);
  const auto o = readArray(f, offs);
  size_t begin = 0;
  for (double endValue : o) {
    const auto end = static_cast<size_t>(endValue);
    if (endValue < 0 || end != endValue || end > c.size() || end < begin)
      fail(f, offs, "offset " + std::to_string(endValue) + " out of range");
    for (size_t k = begin + 1; k + 1 < end; ++k) {
      for (double idx : {c[begin], c[k], c[k + 1]}) {
        if (idx < 0 || idx >= static_cast<double>(mesh.vertices.size()))
          fail(f, conn, "point index " + std::to_string(static_cast<long long>(idx)) + " out of range");
        mesh.indices.push_back(static_cast<unsigned>(idx));
      }
    }
    begin = end;
  }
  return mesh;
}

}  // namespace gaitapp
