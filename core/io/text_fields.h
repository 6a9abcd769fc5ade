#pragma once
// Splitting and trimming the text lines of the table readers (.sto/.mot/TSV, .trc).
#include <string>
#include <vector>

namespace gaitapp {

/// `s` without leading and trailing blanks (space, tab, CR, LF).
std::string trimBlanks(const std::string& s);

/// The fields of a line split on single tabs, each trimmed of blanks; a trailing '\r' is
/// dropped, and a trailing tab gives a last empty field.
std::vector<std::string> splitTabs(std::string line);

}  // namespace gaitapp
