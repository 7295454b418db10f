#pragma once
// A checked view of one TOML table for ahtsim's file readers (models, shakers, and later
// study and identification files): typed getters that name the file, line and key of a
// bad value, and a final check that rejects keys the reader did not use (typos).
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace ahtsim::io {

/// Parses TOML text; a syntax error becomes ahtsim::Error "origin:line:column: ...".
toml::table parse_toml(const std::string& text, const std::string& origin);

class TomlTable {
 public:
  TomlTable(const toml::table& table, std::string origin, std::string path);

  const std::string& path() const { return path_; }
  const std::string& origin() const { return origin_; }
  bool has(const std::string& key) const { return table_->contains(key); }

  /// The node at key (marked as used), or nullptr.
  const toml::node* node(const std::string& key);
  std::optional<std::string> string(const std::string& key);
  std::string required_string(const std::string& key);
  std::optional<double> number(const std::string& key);
  double required_number(const std::string& key);
  std::optional<bool> boolean(const std::string& key);
  std::optional<std::vector<std::string>> strings(const std::string& key);
  /// An array of numbers (integers or floats), or a single number as a one-element array.
  std::optional<std::vector<double>> numbers(const std::string& key);
  std::optional<TomlTable> table(const std::string& key);
  std::vector<TomlTable> tables(const std::string& key);  ///< array of tables
  /// Keys of this table, in file order as far as TOML keeps it.
  std::vector<std::string> keys() const;

  /// Checks the document's `format` key equals `expected` ("ahtsim-model/1", ...).
  void expect_format(const std::string& expected);

  /// Throws for the first key no getter asked for.
  void reject_unknown_keys() const;

  /// "origin:line: path.key" for messages.
  std::string where(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  const toml::table* table_;
  std::string origin_;
  std::string path_;
  std::set<std::string> used_;
};

/// A number as TOML text that reads back to the same double (shortest round trip).
std::string toml_number(double value);
/// A quoted, escaped TOML basic string.
std::string toml_string(const std::string& value);

}  // namespace ahtsim::io
