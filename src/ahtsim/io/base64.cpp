#include "ahtsim/io/base64.h"

#include <cctype>

namespace ahtsim::io {
namespace {

constexpr const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int sextet(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

}  // namespace

std::string encode_base64(std::string_view bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    unsigned v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

std::optional<std::string> decode_base64(std::string_view text) {
  std::string out;
  out.reserve(text.size() / 4 * 3);
  char group[4];
  int filled = 0;
  for (char c : text) {
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    group[filled++] = c;
    if (filled < 4) continue;
    filled = 0;
    const int pads = (group[3] == '=') + (group[2] == '=');
    if (group[2] == '=' && group[3] != '=') return std::nullopt;
    unsigned v = 0;
    for (int k = 0; k < 4; ++k) {
      const int s = k < 4 - pads ? sextet(group[k]) : 0;
      if (s < 0) return std::nullopt;
      v = (v << 6) | static_cast<unsigned>(s);
    }
    for (int k = 0; k < 3 - pads; ++k) out += static_cast<char>((v >> (16 - 8 * k)) & 0xFF);
  }
  if (filled != 0) return std::nullopt;
  return out;
}

}  // namespace ahtsim::io
