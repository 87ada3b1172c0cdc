// JSON for people: nlohmann's ordered_json, indented by two, with arrays of numbers on one line
// (vectors, matrices and joint lists read as they are written in the README).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace surfcap {

/// `value` indented, arrays of numbers inline, and a final newline.
std::string PrettyJson(const nlohmann::ordered_json& value);

}  // namespace surfcap
