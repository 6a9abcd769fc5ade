#include "core/io/xml_util.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/common/properties.h"

namespace gaitapp::xml {

using tinyxml2::XMLElement;

namespace {
// What a tinyxml2 error means for someone editing the file by hand.
const char* describe(tinyxml2::XMLError err) {
  switch (err) {
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: return "the file is empty (no root element)";
    case tinyxml2::XML_ERROR_PARSING: return "an element opened here is never closed (truncated file?)";
    case tinyxml2::XML_ERROR_PARSING_ELEMENT: return "malformed element tag";
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE: return "malformed attribute";
    case tinyxml2::XML_ERROR_PARSING_TEXT: return "malformed text (a stray '<' or '&'?)";
    case tinyxml2::XML_ERROR_PARSING_CDATA: return "malformed CDATA section";
    case tinyxml2::XML_ERROR_PARSING_COMMENT: return "unterminated comment";
    case tinyxml2::XML_ERROR_PARSING_DECLARATION: return "malformed <?xml ...?> declaration";
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN: return "malformed <!...> section";
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT: return "the element opened here is closed by a different tag";
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED: return "elements nested too deeply";
    default: return tinyxml2::XMLDocument::ErrorIDToName(err);
  }
}
}  // namespace

std::string resolvePath(const std::string& file, const std::string& p) {
  namespace fs = std::filesystem;
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return (fs::path(file).parent_path() / p).lexically_normal().string();
}

std::string readFile(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(SourceLoc{path, 0, ""}, "cannot open file: " + ec.message());
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    throw InputError(SourceLoc{path, 0, ""}, "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path, 0, ""}, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void loadFile(tinyxml2::XMLDocument& doc, const std::string& path) { parseText(doc, readFile(path), path); }

void parseText(tinyxml2::XMLDocument& doc, const std::string& text, const std::string& label) {
  tinyxml2::XMLError err = doc.Parse(text.data(), text.size());
  if (err != tinyxml2::XML_SUCCESS) {
    // tinyxml2's ErrorStr() is "Error=NAME ErrorID=N (0xN) Line number=L[: detail]"; keep the detail.
    std::string raw = doc.ErrorStr() ? doc.ErrorStr() : "";
    auto colon = raw.find(": ", raw.find("Line number="));
    std::string detail = colon == std::string::npos ? "" : " (" + raw.substr(colon + 2) + ")";
    throw InputError(SourceLoc{label, std::max(1, doc.ErrorLineNum()), ""},
                     std::string("malformed XML: ") + describe(err) + detail);
  }
  if (!doc.RootElement()) throw InputError(SourceLoc{label, 1, ""}, "malformed XML: no root element");
}

SourceLoc locOf(const std::string& file, const XMLElement* e) {
  return SourceLoc{file, e ? e->GetLineNum() : 0, e ? e->Name() : ""};
}

std::string text(const XMLElement* e) {
  if (!e || !e->GetText()) return "";
  // Trimmed of " \t\r\n" in place, one string made (not a copy, then its substring).
  auto ws = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  const char* b = e->GetText();
  const char* end = b + std::strlen(b);
  while (b < end && ws(*b)) ++b;
  while (end > b && ws(end[-1])) --end;
  return std::string(b, end);
}

const XMLElement* child(const XMLElement* e, const char* name) {
  return e ? e->FirstChildElement(name) : nullptr;
}

const XMLElement* requireChild(const std::string& file, const XMLElement* e, const char* name) {
  const XMLElement* c = child(e, name);
  if (!c) {
    std::string owner = e ? std::string(e->Name()) : "";
    std::string n = nameAttr(e);
    throw InputError(locOf(file, e), std::string("missing <") + name + "> in " + owner +
                                         (n.empty() ? "" : " '" + n + "'"));
  }
  return c;
}

void requireKnown(const std::string& file, const XMLElement* e, const std::set<std::string>& known) {
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
    if (!known.count(c->Name())) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError(locOf(file, c), std::string("unknown element in <") + e->Name() + "> (expected one of: " + list + ")");
    }
}

std::string childText(const XMLElement* e, const char* name, const std::string& fallback) {
  const XMLElement* c = child(e, name);
  return c ? text(c) : fallback;
}

double childDouble(const std::string& file, const XMLElement* e, const char* name, double fallback) {
  const XMLElement* c = child(e, name);
  if (!c) return fallback;
  return parseDouble(text(c), locOf(file, c));
}

std::vector<double> childDoubles(const std::string& file, const XMLElement* e, const char* name, int n) {
  const XMLElement* c = child(e, name);
  if (!c) return {};
  std::vector<double> v = parseDoubles(text(c), locOf(file, c));
  if (n >= 0 && static_cast<int>(v.size()) != n)
    throw InputError(locOf(file, c), "expected " + std::to_string(n) + " numbers, got " +
                                         std::to_string(v.size()));
  return v;
}

bool childBool(const std::string& file, const XMLElement* e, const char* name, bool fallback) {
  const XMLElement* c = child(e, name);
  if (!c) return fallback;
  return parseBool(text(c), locOf(file, c));
}

std::string nameAttr(const XMLElement* e) {
  const char* n = e ? e->Attribute("name") : nullptr;
  return n ? n : "";
}

const XMLElement* findDescendant(const XMLElement* e, const char* name) {
  for (const XMLElement* c = e ? e->FirstChildElement() : nullptr; c; c = c->NextSiblingElement()) {
    if (std::strcmp(c->Name(), name) == 0) return c;
    if (const XMLElement* d = findDescendant(c, name)) return d;
  }
  return nullptr;
}

std::vector<const XMLElement*> setObjects(const XMLElement* set) {
  std::vector<const XMLElement*> out;
  const XMLElement* objects = child(set, "objects");
  if (!objects) return out;
  for (const XMLElement* e = objects->FirstChildElement(); e; e = e->NextSiblingElement()) out.push_back(e);
  return out;
}

}  // namespace gaitapp::xml
