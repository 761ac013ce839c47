/// @file FlatJson.cpp
/// Recursive-descent JSON reader that keeps only the numeric and string leaves.
#include "apps/io/FlatJson.hpp"
#include "apps/io/TextUtil.hpp"

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace slamsph::app {
namespace {

/// Nesting deeper than this is rejected (no stack exhaustion on hostile input).
constexpr int kMaxDepth = 64;

/// Parses one document into a FlatJson.
class JsonFlattener {
 public:
  JsonFlattener(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  FlatJson parse() {
    value("", 0);
    skipBlanks();
    if (at_ != text_.size()) fail("unexpected text after the JSON value");
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(source_ + ": malformed JSON at byte " + std::to_string(at_) + ": " +
                             what);
  }

  void skipBlanks() {
    while (at_ < text_.size() &&
           (text_[at_] == ' ' || text_[at_] == '\t' || text_[at_] == '\n' || text_[at_] == '\r'))
      ++at_;
  }

  char peek() {
    skipBlanks();
    if (at_ >= text_.size()) fail("unexpected end");
    return text_[at_];
  }

  void expectChar(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++at_;
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  void value(const std::string& path, int depth) {
    if (depth > kMaxDepth) fail("nested too deeply");
    const char c = peek();
    if (c == '{') {
      object(path, depth);
    } else if (c == '[') {
      array(path, depth);
    } else if (c == '"') {
      out_.strings[path] = string();
    } else if (literal("true") || literal("false") || literal("null")) {
      // booleans and null are not table values
    } else {
      out_.numbers[path] = number();
    }
  }

  void object(const std::string& path, int depth) {
    expectChar('{');
    if (peek() == '}') {
      ++at_;
      return;
    }
    while (true) {
      if (peek() != '"') fail("expected a string key");
      const std::string key = string();
      expectChar(':');
      value(join(path, key), depth + 1);
      if (peek() == ',') {
        ++at_;
        continue;
      }
      expectChar('}');
      return;
    }
  }

  void array(const std::string& path, int depth) {
    expectChar('[');
    if (peek() == ']') {
      ++at_;
      return;
    }
    for (std::size_t i = 0;; ++i) {
      value(join(path, std::to_string(i)), depth + 1);
      if (peek() == ',') {
        ++at_;
        continue;
      }
      expectChar(']');
      return;
    }
  }

  bool literal(std::string_view word) {
    if (text_.substr(at_, word.size()) != word) return false;
    at_ += word.size();
    return true;
  }

  double number() {
    const std::size_t begin = at_;
    while (at_ < text_.size() &&
           std::string_view("+-0123456789.eE").find(text_[at_]) != std::string_view::npos)
      ++at_;
    double value = 0.0;
    const char* first = text_.data() + begin;
    const char* last = text_.data() + at_;
    const auto result = std::from_chars(first, last, value);
    if (begin == at_ || result.ec != std::errc() || result.ptr != last) {
      at_ = begin;
      fail("expected a value");
    }
    return value;
  }

  unsigned hex4() {
    if (at_ + 4 > text_.size()) fail("short \\u escape");
    unsigned cp = 0;
    const auto result = std::from_chars(text_.data() + at_, text_.data() + at_ + 4, cp, 16);
    if (result.ec != std::errc() || result.ptr != text_.data() + at_ + 4) fail("bad \\u escape");
    at_ += 4;
    return cp;
  }

  std::string string() {
    ++at_;  // the opening quote
    std::string out;
    while (true) {
      if (at_ >= text_.size()) fail("unterminated string");
      const char c = text_[at_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (at_ >= text_.size()) fail("unterminated string");
      const char e = text_[at_++];
      switch (e) {
        case '"':
        case '\\':
        case '/':
          out += e;
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xD800 && cp <= 0xDBFF && text_.substr(at_, 2) == "\\u") {
            at_ += 2;
            const unsigned low = hex4();
            cp = (low >= 0xDC00 && low <= 0xDFFF) ? 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00)
                                                  : 0xFFFD;
          } else if (cp >= 0xD800 && cp <= 0xDFFF) {
            cp = 0xFFFD;
          }
          appendUtf8(out, cp);
          break;
        }
        default:
          fail("bad escape in a string");
      }
    }
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t at_ = 0;
  FlatJson out_;
};

}  // namespace

FlatJson flattenJson(const std::string& text, const std::string& source) {
  return JsonFlattener(text, source).parse();
}

FlatJson readFlatJson(const std::string& path) {
  const std::optional<std::string> text = readTextFile(path);
  if (!text) throw std::runtime_error("cannot read " + path);
  return flattenJson(*text, path);
}

}  // namespace slamsph::app
