#include "text.hpp"

#include <cstdio>
#include <iostream>
#include <streambuf>

namespace hebbsim {

namespace {

// The length of the valid UTF-8 sequence at s[0] (1 to 4), 0 when it is not one, or -1 when
// s ends before it does (it may go on in the next write).
int utf8_length(std::string_view s) {
  const auto b = [&](size_t i) { return static_cast<unsigned char>(s[i]); };
  const unsigned char c = b(0);
  if (c < 0x80) return 1;
  int n = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
  if (n == 0) return 0;
  for (int i = 1; i < n; ++i) {
    if (static_cast<size_t>(i) >= s.size()) return -1;
    if ((b(i) & 0xC0) != 0x80) return 0;
  }
  // Overlong forms, surrogates, past U+10FFFF, and the C1 controls (U+0080 to U+009F).
  if ((c == 0xE0 && b(1) < 0xA0) || (c == 0xED && b(1) >= 0xA0) || (c == 0xF0 && b(1) < 0x90) ||
      (c == 0xF4 && b(1) >= 0x90) || (c == 0xC2 && b(1) < 0xA0))
    return 0;
  return n;
}

// printable() of as much of `s` as is whole; the length used (a sequence cut at the end of
// `s` is left for the next call unless `last`).
size_t escape_into(std::string& out, std::string_view s, bool keep_lines, bool last) {
  size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    if ((c == '\n' || c == '\t') && keep_lines) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    const int n = c >= 0x80 ? utf8_length(s.substr(i)) : 0;
    if (n < 0 && !last) break;
    if (n > 0) {
      out.append(s.data() + i, static_cast<size_t>(n));
      i += static_cast<size_t>(n);
      continue;
    }
    char hex[8];
    std::snprintf(hex, sizeof hex, "\\x%02x", c);
    out += c == '\n' ? "\\n" : c == '\r' ? "\\r" : c == '\t' ? "\\t" : c == 0x1B ? "\\e" : hex;
    ++i;
  }
  return i;
}

// A stream buffer that escapes what goes through it into another one.
class EscapingBuffer : public std::streambuf {
 public:
  explicit EscapingBuffer(std::streambuf* to) : to_(to) {}

 protected:
  int_type overflow(int_type c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    pending_.append(s, static_cast<size_t>(n));
    std::string out;
    pending_.erase(0, escape_into(out, pending_, true, false));
    if (to_->sputn(out.data(), static_cast<std::streamsize>(out.size())) !=
        static_cast<std::streamsize>(out.size()))
      return 0;
    return n;
  }
  int sync() override {
    std::string out;
    escape_into(out, pending_, true, true);
    pending_.clear();
    to_->sputn(out.data(), static_cast<std::streamsize>(out.size()));
    return to_->pubsync();
  }

 private:
  std::streambuf* to_;
  std::string pending_;  // the start of a UTF-8 sequence the next write may finish
};

}  // namespace

std::string printable(std::string_view s, bool keep_lines) {
  std::string out;
  escape_into(out, s, keep_lines, true);
  return out;
}

std::string markdown_cell(std::string_view s) {
  std::string out;
  for (char c : printable(s)) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

void escape_terminal_output() {
  // Never destroyed: std::cout and std::cerr write through them until the very end.
  std::cout.rdbuf(new EscapingBuffer(std::cout.rdbuf()));
  std::cerr.rdbuf(new EscapingBuffer(std::cerr.rdbuf()));
}

}  // namespace hebbsim
