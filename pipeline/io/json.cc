#include "pipeline/io/json.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "pipeline/io/text_format.h"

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
      while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) {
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
    } else if (c == '-' || IsDigit(c)) {
      v.type = JsonValue::Type::kNumber;
      v.number = Number();
    } else {
      Fail(std::string("unexpected character '") + c + "'");
    }
    return v;
  }
  static bool IsDigit(char c) { return c >= '0' && c <= '9'; }
  // RFC 8259's number: -? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)?, finite as a double.
  double Number() {
    const size_t start = i_;
    size_t j = i_;
    const auto digits = [&] {
      const size_t from = j;
      while (j < s_.size() && IsDigit(s_[j])) ++j;
      return j - from;
    };
    if (j < s_.size() && s_[j] == '-') ++j;
    if (j < s_.size() && s_[j] == '0') {
      ++j;
    } else if (digits() == 0) {
      Fail("malformed number");
    }
    if (j < s_.size() && s_[j] == '.') {
      ++j;
      if (digits() == 0) Fail("malformed number: a digit must follow '.'");
    }
    if (j < s_.size() && (s_[j] == 'e' || s_[j] == 'E')) {
      ++j;
      if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
      if (digits() == 0) Fail("malformed number: a digit must follow the exponent");
    }
    if (j < s_.size() &&
        (IsDigit(s_[j]) || s_[j] == '.' || s_[j] == 'e' || s_[j] == 'E' || s_[j] == '+' || s_[j] == '-')) {
      Fail("malformed number (no leading zeros)");
    }
    double value = 0;
    const auto r = std::from_chars(s_.data() + start, s_.data() + j, value);
    if (r.ec != std::errc() || r.ptr != s_.data() + j || !std::isfinite(value)) Fail("malformed number");
    i_ = j;
    return value;
  }
  // Four hex digits of a \u escape.
  unsigned Hex4() {
    if (i_ + 4 > s_.size()) Fail("bad \\u escape");
    unsigned code = 0;
    for (int k = 0; k < 4; ++k) {
      const char h = s_[i_ + k];
      const int d = IsDigit(h)               ? h - '0'
                    : (h >= 'a' && h <= 'f') ? h - 'a' + 10
                    : (h >= 'A' && h <= 'F') ? h - 'A' + 10
                                             : -1;
      if (d < 0) Fail("bad \\u escape");
      code = code * 16 + static_cast<unsigned>(d);
    }
    i_ += 4;
    return code;
  }
  // A \u escape (after the 'u'), a surrogate pair as one code point, appended as UTF-8.
  void Unicode(std::string& out) {
    unsigned code = Hex4();
    if (code >= 0xDC00 && code <= 0xDFFF) Fail("lone low surrogate in a \\u escape");
    if (code >= 0xD800 && code <= 0xDBFF) {
      if (s_.compare(i_, 2, "\\u") != 0) Fail("high surrogate without its low half");
      i_ += 2;
      const unsigned low = Hex4();
      if (low < 0xDC00 || low > 0xDFFF) Fail("high surrogate without its low half");
      code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
    }
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }
  std::string String() {
    ++i_;  // opening quote
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      char c = s_[i_++];
      if (c == '\n') Fail("line break inside a string");
      if (static_cast<unsigned char>(c) < 0x20) Fail("control character inside a string (escape it)");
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
          case 'u':
            Unicode(out);
            break;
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

namespace {

void Write(const JsonValue& v, std::string& out) {
  switch (v.type) {
    case JsonValue::Type::kNull:
      out += "null";
      break;
    case JsonValue::Type::kBool:
      out += v.boolean ? "true" : "false";
      break;
    case JsonValue::Type::kNumber:
      out += JsonNumber(v.number);
      break;
    case JsonValue::Type::kString:
      out += JsonString(v.string);
      break;
    case JsonValue::Type::kArray:
      out += '[';
      for (size_t i = 0; i < v.array.size(); ++i) {
        if (i) out += ',';
        Write(v.array[i], out);
      }
      out += ']';
      break;
    case JsonValue::Type::kObject:
      out += '{';
      for (size_t i = 0; i < v.object.size(); ++i) {
        if (i) out += ',';
        out += JsonString(v.object[i].first) + ':';
        Write(v.object[i].second, out);
      }
      out += '}';
      break;
  }
}

}  // namespace

std::string WriteJson(const JsonValue& value) {
  std::string out;
  Write(value, out);
  return out;
}

}  // namespace surfcap
