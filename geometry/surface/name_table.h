// The names of an enum's values as users type and read them (command line, configuration, summary):
// one table per enum gives both directions and the error message.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace surfcap {

template <typename Enum>
class NameTable {
 public:
  NameTable(std::initializer_list<std::pair<Enum, const char*>> names) : names_(names) {}
  const char* Name(Enum value) const {
    for (const auto& [v, name] : names_) {
      if (v == value) return name;
    }
    return "?";
  }
  /// Throws std::invalid_argument "expected a, b or c, got 'x'".
  Enum Parse(const std::string& text) const {
    std::string expected;
    for (size_t i = 0; i < names_.size(); ++i) {
      if (text == names_[i].second) return names_[i].first;
      expected += (i == 0 ? "" : i + 1 == names_.size() ? " or " : ", ") + std::string(names_[i].second);
    }
    throw std::invalid_argument("expected " + expected + ", got '" + text + "'");
  }

 private:
  std::vector<std::pair<Enum, const char*>> names_;
};

}  // namespace surfcap
