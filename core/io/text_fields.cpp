#include "core/io/text_fields.h"

#include <charconv>
#include <cstdlib>

namespace gaitapp {

std::string trimBlanks(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  size_t e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

namespace {
bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
}  // namespace

bool isBlank(const std::string& s) {
  for (char c : s)
    if (!blank(c)) return false;
  return true;
}

void splitTabSpans(const std::string& line, std::vector<std::pair<size_t, size_t>>& spans) {
  spans.clear();
  const size_t n = !line.empty() && line.back() == '\r' ? line.size() - 1 : line.size();
  size_t b = 0;
  for (;;) {
    size_t e = line.find('\t', b);
    if (e == std::string::npos || e > n) e = n;
    size_t fb = b, fe = e;
    while (fb < fe && blank(line[fb])) ++fb;
    while (fe > fb && blank(line[fe - 1])) --fe;
    spans.emplace_back(fb, fe);
    if (e == n) break;
    b = e + 1;
  }
}

std::vector<std::string> splitTabs(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> out;
  size_t b = 0;
  for (;;) {
    size_t e = line.find('\t', b);
    out.push_back(trimBlanks(line.substr(b, e == std::string::npos ? std::string::npos : e - b)));
    if (e == std::string::npos) break;
    b = e + 1;
  }
  return out;
}

bool parseDouble(const std::string& field, double& v) {
  const char* b = field.data();
  const char* e = b + field.size();
  const auto r = std::from_chars(b, e, v);
  if (r.ec == std::errc() && r.ptr == e && !field.empty()) return true;
  char* end = nullptr;
  v = std::strtod(b, &end);
  return end != b && *end == '\0';
}

bool parseDouble(const char* b, const char* e, double& v) {
  const auto r = std::from_chars(b, e, v);
  if (r.ec == std::errc() && r.ptr == e && b != e) return true;
  return parseDouble(std::string(b, e), v);  // strtod needs the terminator
}

char* formatG(char* buf, double v, int digits) {
  return std::to_chars(buf, buf + 32, v, std::chars_format::general, digits).ptr;
}

}  // namespace gaitapp
