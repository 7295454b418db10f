#pragma once
// Lookup both ways in a table of (enum value, file-format name) pairs, shared by the anatomy
// enums written in build files (FrameRule, InertiaMethod).
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ahtsim::anatomy {

template <class Enum>
using NameTable = std::vector<std::pair<Enum, std::string>>;

/// The name of `value` in `table`, or "?" when it has none.
template <class Enum>
std::string name_in(const NameTable<Enum>& table, Enum value) {
  for (const auto& [v, n] : table)
    if (v == value) return n;
  return "?";
}

/// The value named `text` in `table`, or nullopt.
template <class Enum>
std::optional<Enum> value_named(const NameTable<Enum>& table, const std::string& text) {
  for (const auto& [v, n] : table)
    if (n == text) return v;
  return std::nullopt;
}

}  // namespace ahtsim::anatomy
