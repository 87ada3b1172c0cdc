#include "pipeline/json.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace surfcap {
namespace {

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}

  JsonValue Document() {
    JsonValue v = Value(0);
    Skip();
    if (i_ != s_.size()) Fail("unexpected text after the JSON value");
    return v;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error("line " + std::to_string(line_) + ": " + what);
  }
  // Whitespace and // comments (to the end of the line).
  void Skip() {
    for (;;) {
      while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) {
        if (s_[i_] == '\n') ++line_;
        ++i_;
      }
      if (i_ + 1 < s_.size() && s_[i_] == '/' && s_[i_ + 1] == '/') {
        while (i_ < s_.size() && s_[i_] != '\n') ++i_;
        continue;
      }
      return;
    }
  }
  bool Eat(char c) {
    Skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  void Expect(char c) {
    if (!Eat(c)) Fail(std::string("expected '") + c + "'");
  }
  JsonValue Value(int depth) {
    if (depth > 64) Fail("nesting too deep");
    Skip();
    if (i_ >= s_.size()) Fail("unexpected end of file");
    JsonValue v;
    v.line = line_;
    const char c = s_[i_];
    if (c == '{') {
      ++i_;
      v.type = JsonValue::Type::kObject;
      if (Eat('}')) return v;
      do {
        Skip();
        if (i_ >= s_.size() || s_[i_] != '"') Fail("expected a key in double quotes");
        std::string key = String();
        for (const auto& kv : v.object) {
          if (kv.first == key) Fail("duplicate key '" + key + "'");
        }
        Expect(':');
        JsonValue child = Value(depth + 1);
        v.object.emplace_back(std::move(key), std::move(child));
      } while (Eat(','));
      Expect('}');
    } else if (c == '[') {
      ++i_;
      v.type = JsonValue::Type::kArray;
      if (Eat(']')) return v;
      do {
        v.array.push_back(Value(depth + 1));
      } while (Eat(','));
      Expect(']');
    } else if (c == '"') {
      v.type = JsonValue::Type::kString;
      v.string = String();
    } else if (s_.compare(i_, 4, "true") == 0) {
      i_ += 4;
      v.type = JsonValue::Type::kBool;
      v.boolean = true;
    } else if (s_.compare(i_, 5, "false") == 0) {
      i_ += 5;
      v.type = JsonValue::Type::kBool;
    } else if (s_.compare(i_, 4, "null") == 0) {
      i_ += 4;
    } else if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) {
      v.type = JsonValue::Type::kNumber;
      size_t j = i_ + (c == '-');
      while (j < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[j])) || s_[j] == '.' ||
                               s_[j] == 'e' || s_[j] == 'E' || s_[j] == '+' || s_[j] == '-')) {
        ++j;
      }
      const auto r = std::from_chars(s_.data() + i_, s_.data() + j, v.number);
      if (r.ec != std::errc() || r.ptr != s_.data() + j || !std::isfinite(v.number)) Fail("malformed number");
      i_ = j;
    } else {
      Fail(std::string("unexpected character '") + c + "'");
    }
    return v;
  }
  std::string String() {
    ++i_;  // opening quote
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      char c = s_[i_++];
      if (c == '\n') Fail("line break inside a string");
      if (c == '\\') {
        if (i_ >= s_.size()) Fail("unterminated string");
        const char e = s_[i_++];
        switch (e) {
          case '"':
            out += '"';
            break;
          case '\\':
            out += '\\';
            break;
          case '/':
            out += '/';
            break;
          case 'n':
            out += '\n';
            break;
          case 't':
            out += '\t';
            break;
          case 'r':
            out += '\r';
            break;
          case 'b':
            out += '\b';
            break;
          case 'f':
            out += '\f';
            break;
          case 'u': {
            if (i_ + 4 > s_.size()) Fail("bad \\u escape");
            unsigned code = 0;
            const auto r = std::from_chars(s_.data() + i_, s_.data() + i_ + 4, code, 16);
            if (r.ptr != s_.data() + i_ + 4) Fail("bad \\u escape");
            i_ += 4;
            if (code < 0x80) {
              out += static_cast<char>(code);
            } else if (code < 0x800) {
              out += static_cast<char>(0xC0 | (code >> 6));
              out += static_cast<char>(0x80 | (code & 0x3F));
            } else {
              out += static_cast<char>(0xE0 | (code >> 12));
              out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
              out += static_cast<char>(0x80 | (code & 0x3F));
            }
            break;
          }
          default:
            Fail("bad escape in a string");
        }
      } else {
        out += c;
      }
    }
    if (i_ >= s_.size()) Fail("unterminated string");
    ++i_;
    return out;
  }

  const std::string& s_;
  size_t i_ = 0;
  int line_ = 1;
};

}  // namespace

JsonValue ParseJson(const std::string& text) {
  if (text.size() > (1u << 20)) throw std::runtime_error("line 1: file larger than 1 MiB");
  return Parser(text).Document();
}

const char* JsonTypeName(JsonValue::Type t) {
  switch (t) {
    case JsonValue::Type::kNull:
      return "null";
    case JsonValue::Type::kBool:
      return "a boolean";
    case JsonValue::Type::kNumber:
      return "a number";
    case JsonValue::Type::kString:
      return "a string";
    case JsonValue::Type::kArray:
      return "an array";
    case JsonValue::Type::kObject:
      return "an object";
  }
  return "?";
}

}  // namespace surfcap
