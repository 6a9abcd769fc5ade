#pragma once
// Small helpers over tinyxml2 that attach file:line:element context to every error.
// Only the readers (core/model/osim_reader, study and IO readers) include this.
#include <set>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "core/common/error.h"

namespace gaitapp::xml {

/// Parses a whole file; throws InputError "file:line: malformed XML: ..." on failure.
void loadFile(tinyxml2::XMLDocument& doc, const std::string& path);
/// Parses XML text already in memory; `label` names it in errors (as a file path would).
void parseText(tinyxml2::XMLDocument& doc, const std::string& text, const std::string& label);
/// Contents of a regular file; throws InputError if it cannot be opened or is not a file.
std::string readFile(const std::string& path);
/// A path written inside the XML file `file`: absolute, or relative to that file's folder.
std::string resolvePath(const std::string& file, const std::string& p);

SourceLoc locOf(const std::string& file, const tinyxml2::XMLElement* e);

/// Trimmed text of an element (empty if none).
std::string text(const tinyxml2::XMLElement* e);
/// Child element by name or nullptr.
const tinyxml2::XMLElement* child(const tinyxml2::XMLElement* e, const char* name);
/// Child element that must exist.
const tinyxml2::XMLElement* requireChild(const std::string& file, const tinyxml2::XMLElement* e,
                                         const char* name);
/// Throws InputError at the first child element of `e` whose name is not in `known`, listing
/// the names that are allowed there.
void requireKnown(const std::string& file, const tinyxml2::XMLElement* e, const std::set<std::string>& known);
/// Text of a child (or fallback if absent).
std::string childText(const tinyxml2::XMLElement* e, const char* name, const std::string& fallback = "");
/// Finite double from a child's text, fallback if absent.
double childDouble(const std::string& file, const tinyxml2::XMLElement* e, const char* name,
                   double fallback);
/// Finite doubles (exactly n if n >= 0) from a child's text; empty if absent.
std::vector<double> childDoubles(const std::string& file, const tinyxml2::XMLElement* e,
                                 const char* name, int n = -1);
bool childBool(const std::string& file, const tinyxml2::XMLElement* e, const char* name, bool fallback);
/// Attribute "name" of an element (empty if none).
std::string nameAttr(const tinyxml2::XMLElement* e);
/// First descendant element named `name` (depth first), or nullptr.
const tinyxml2::XMLElement* findDescendant(const tinyxml2::XMLElement* e, const char* name);
/// Elements directly inside <objects> of a set element (BodySet, JointSet, ...).
std::vector<const tinyxml2::XMLElement*> setObjects(const tinyxml2::XMLElement* set);

}  // namespace gaitapp::xml
