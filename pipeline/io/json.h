// A small strict JSON reader for configuration files (RFC 8259, no trailing commas), plus // line
// comments so that a configuration can explain itself; line numbers in its error messages.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace surfcap {

struct JsonValue {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject } type = Type::kNull;
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<JsonValue> array;
  std::vector<std::pair<std::string, JsonValue>> object;  ///< In file order; duplicate keys are an error.
  int line = 1;                                           ///< Where the value starts.
};

/// Parses `text`; throws std::runtime_error("line N: ...") on malformed input. Nesting is limited to
/// 64 levels and the text to 1 MiB.
JsonValue ParseJson(const std::string& text);

const char* JsonTypeName(JsonValue::Type t);

/// `value` as compact JSON (no spaces, keys in their order, numbers in shortest round-trip form):
/// ParseJson reads it back to the same value.
std::string WriteJson(const JsonValue& value);

}  // namespace surfcap
