#include "pipeline/io/json_format.h"

#include <algorithm>

namespace surfcap {
namespace {

void Write(const nlohmann::ordered_json& v, int indent, std::string& out) {
  const std::string pad(indent + 2, ' ');
  if (v.is_object() && !v.empty()) {
    out += "{\n";
    bool first = true;
    for (const auto& [key, value] : v.items()) {
      out += (first ? "" : ",\n") + pad + nlohmann::ordered_json(key).dump() + ": ";
      Write(value, indent + 2, out);
      first = false;
    }
    out += "\n" + std::string(indent, ' ') + "}";
  } else if (v.is_array() && !v.empty() &&
             !std::all_of(v.begin(), v.end(), [](const auto& e) { return e.is_number(); })) {
    out += "[\n";
    for (size_t i = 0; i < v.size(); ++i) {
      out += (i ? ",\n" : "") + pad;
      Write(v[i], indent + 2, out);
    }
    out += "\n" + std::string(indent, ' ') + "]";
  } else if (v.is_array()) {
    out += "[";
    for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i].dump();
    out += "]";
  } else {
    out += v.dump();
  }
}

}  // namespace

std::string PrettyJson(const nlohmann::ordered_json& value) {
  std::string out;
  Write(value, 0, out);
  return out + "\n";
}

}  // namespace surfcap
