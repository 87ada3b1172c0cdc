// The strict JSON reader alone: never crashes, and what it accepts reads back the same after being
// printed again (strings escaped, numbers in shortest round-trip form).
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "pipeline/io/json.h"
#include "pipeline/io/text_format.h"

namespace {

void Print(const surfcap::JsonValue& v, std::string& out) {
  using Type = surfcap::JsonValue::Type;
  switch (v.type) {
    case Type::kNull:
      out += "null";
      break;
    case Type::kBool:
      out += v.boolean ? "true" : "false";
      break;
    case Type::kNumber:
      out += surfcap::JsonNumber(v.number);
      break;
    case Type::kString:
      out += surfcap::JsonString(v.string);
      break;
    case Type::kArray:
      out += '[';
      for (size_t i = 0; i < v.array.size(); ++i) {
        if (i) out += ',';
        Print(v.array[i], out);
      }
      out += ']';
      break;
    case Type::kObject:
      out += '{';
      for (size_t i = 0; i < v.object.size(); ++i) {
        if (i) out += ',';
        out += surfcap::JsonString(v.object[i].first) + ':';
        Print(v.object[i].second, out);
      }
      out += '}';
      break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  surfcap::JsonValue v;
  try {
    v = surfcap::ParseJson(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const std::runtime_error&) {
    return 0;
  }
  std::string once, twice;
  Print(v, once);
  Print(surfcap::ParseJson(once), twice);
  if (once != twice) std::abort();
  return 0;
}
