#pragma once
// Splitting and trimming the text lines of the table readers (.sto/.mot/TSV, .trc), and the
// numbers in them read and written fast (std::from_chars / std::to_chars).
#include <string>
#include <utility>
#include <vector>

namespace gaitapp {

/// `s` without leading and trailing blanks (space, tab, CR, LF).
std::string trimBlanks(const std::string& s);

/// Whether `s` is blanks only (trimBlanks(s).empty(), without the copy).
bool isBlank(const std::string& s);

/// The fields of a line split on single tabs, each trimmed of blanks; a trailing '\r' is
/// dropped, and a trailing tab gives a last empty field.
std::vector<std::string> splitTabs(std::string line);
/// The same fields as [begin, end) offsets into `line` (no copies), into `spans`.
void splitTabSpans(const std::string& line, std::vector<std::pair<size_t, size_t>>& spans);

/// The number a whole field spells, exactly as strtod reads it: std::from_chars (correctly
/// rounded, as strtod is, and several times faster) where it takes the whole field, strtod
/// otherwise (a '+' sign, hex, leading blanks, out of range), so that every field reads as
/// before. False when the field is not one number (empty, or junk after it); NaN and
/// infinities read as such.
bool parseDouble(const std::string& field, double& v);
/// The same for the field [b, e) of a longer text.
bool parseDouble(const char* b, const char* e, double& v);

/// v with `digits` significant digits into buf (no terminator), exactly as printf's "%.<digits>g"
/// writes it (std::to_chars, several times faster); returns the end. buf needs 32 chars.
char* formatG(char* buf, double v, int digits);

}  // namespace gaitapp
