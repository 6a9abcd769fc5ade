#pragma once
// Typed JSON objects from one field list (docs/architecture.md, "Typed results"). A struct
// names each member once, with its key, in a static member template
//
//   template <class Self, class V> static void fields(Self& s, V& v) {
//     v("speed_m_s", s.speed);
//     v("muscle_force_integral_ns", s.muscleForceIntegral);
//   }
//
// toJsonObject writes the members in that order; readJsonObject reads them back with the same
// keys and types, and throws InputError naming the file and the key path ("summary.json:
// <optimization.p_final.x_oto>: expected a number, got a string") at the first member that is
// missing or has the wrong type. Keys the list does not name are ignored (a newer writer's).
// Member types: double, int, bool, std::string, a struct with `fields`, std::optional<T>
// (absent when empty) and KeyedList<T> (an object whose keys are data, in file order).
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/error.h"

namespace gaitapp {

/// A JSON object whose keys are data (muscle names, parameter names), in order.
template <class T>
using KeyedList = std::vector<std::pair<std::string, T>>;

namespace json_fields {

// Writing.
inline nlohmann::ordered_json toJson(double v) { return v; }
inline nlohmann::ordered_json toJson(int v) { return v; }
inline nlohmann::ordered_json toJson(bool v) { return v; }
inline nlohmann::ordered_json toJson(const std::string& v) { return v; }
template <class T>
nlohmann::ordered_json toJson(const KeyedList<T>& list);
template <class T>
nlohmann::ordered_json toJson(const T& s);

struct Writer {
  nlohmann::ordered_json& j;
  template <class T>
  void operator()(const char* key, const T& v) {
    j[key] = toJson(v);
  }
  template <class T>
  void operator()(const char* key, const std::optional<T>& v) {
    if (v) j[key] = toJson(*v);
  }
};

template <class T>
nlohmann::ordered_json toJson(const KeyedList<T>& list) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [key, v] : list) j[key] = toJson(v);
  return j;
}

template <class T>
nlohmann::ordered_json toJson(const T& s) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  Writer w{j};
  T::fields(s, w);
  return j;
}

// Reading (ordered_json, so that a KeyedList keeps the file's order): `file` and the dotted
// path of the value.
struct Where {
  const std::string& file;
  std::string key;
};

[[noreturn]] inline void fail(const Where& at, const std::string& msg) {
  throw InputError(SourceLoc{at.file, 0, at.key}, msg);
}

inline const char* typeOf(const nlohmann::ordered_json& j) {
  return j.is_number() ? "a number" : j.is_string() ? "a string" : j.is_boolean() ? "true or false" :
         j.is_object() ? "an object" : j.is_array() ? "an array" : "null";
}

inline void read(const nlohmann::ordered_json& j, const Where& at, double& v) {
  if (!j.is_number()) fail(at, std::string("expected a number, got ") + typeOf(j));
  v = j.get<double>();
}
inline void read(const nlohmann::ordered_json& j, const Where& at, int& v) {
  if (!j.is_number_integer()) fail(at, std::string("expected a whole number, got ") + typeOf(j));
  const auto w = j.get<long long>();
  if (w < std::numeric_limits<int>::min() || w > std::numeric_limits<int>::max())
    fail(at, "whole number out of range: " + std::to_string(w));
  v = static_cast<int>(w);
}
inline void read(const nlohmann::ordered_json& j, const Where& at, bool& v) {
  if (!j.is_boolean()) fail(at, std::string("expected true or false, got ") + typeOf(j));
  v = j.get<bool>();
}
inline void read(const nlohmann::ordered_json& j, const Where& at, std::string& v) {
  if (!j.is_string()) fail(at, std::string("expected a string, got ") + typeOf(j));
  v = j.get<std::string>();
}
template <class T>
void read(const nlohmann::ordered_json& j, const Where& at, KeyedList<T>& list);
template <class T>
void read(const nlohmann::ordered_json& j, const Where& at, T& s);

struct Reader {
  const nlohmann::ordered_json& j;
  const Where& at;
  Where child(const char* key) const { return {at.file, at.key.empty() ? key : at.key + "." + key}; }
  template <class T>
  void operator()(const char* key, T& v) {
    const auto it = j.find(key);
    if (it == j.end()) fail(child(key), "missing");
    read(*it, child(key), v);
  }
  template <class T>
  void operator()(const char* key, std::optional<T>& v) {
    const auto it = j.find(key);
    v.reset();
    if (it == j.end()) return;
    v.emplace();
    read(*it, child(key), *v);
  }
};

// An empty list was written as null by earlier versions (an object without members).
template <class T>
void read(const nlohmann::ordered_json& j, const Where& at, KeyedList<T>& list) {
  list.clear();
  if (j.is_null()) return;
  if (!j.is_object()) fail(at, std::string("expected an object, got ") + typeOf(j));
  for (auto it = j.begin(); it != j.end(); ++it) {
    list.emplace_back(it.key(), T{});
    read(it.value(), Where{at.file, at.key + "." + it.key()}, list.back().second);
  }
}

template <class T>
void read(const nlohmann::ordered_json& j, const Where& at, T& s) {
  if (!j.is_object()) fail(at, std::string("expected an object, got ") + typeOf(j));
  Reader r{j, at};
  T::fields(s, r);
}

}  // namespace json_fields

/// The key under which the field list names a member, e.g. jsonKeyOf(&GaitSummary::speed) ==
/// "speed_m_s" (for column names that follow the file's keys); nullptr if it names none.
template <class T, class M>
const char* jsonKeyOf(M T::*member) {
  T probe{};
  const void* target = &(probe.*member);
  const char* key = nullptr;
  auto find = [&](const char* k, const auto& field) {
    if (static_cast<const void*>(&field) == target) key = k;
  };
  T::fields(probe, find);
  return key;
}

/// The object of s's field list, in its order.
template <class T>
nlohmann::ordered_json toJsonObject(const T& s) {
  return json_fields::toJson(s);
}

/// s read back from j by the same field list; throws InputError("file: <key>: ...") at the
/// first missing or mistyped member.
template <class T>
T readJsonObject(const nlohmann::ordered_json& j, const std::string& file) {
  T s{};
  json_fields::read(j, json_fields::Where{file, ""}, s);
  return s;
}

}  // namespace gaitapp
