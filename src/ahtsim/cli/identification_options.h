#pragma once
// The options `ahtsim identify` and `ahtsim sensitivity` share: both read one identification
// file (docs/identification.md) and write their outputs to one directory.
#include <string>

#include <CLI/CLI.hpp>

namespace ahtsim::cli {

struct IdentificationFileOptions {
  std::string file;
  std::string out;  ///< empty: ahtsim-out/<command>/<file stem>
  int threads = 0;  ///< 0: the file's fit.threads
};

/// Adds the positional `file` and --out, --threads to the subcommand `c` (named `command`).
void add_identification_file_options(CLI::App& c, IdentificationFileOptions& o, const std::string& command);

/// The output directory: --out, or ahtsim-out/<command>/<file stem>. Throws ahtsim::Error
/// naming --out when it is an existing file or lies under one; creates nothing. Called
/// before the fit, so a bad --out fails at once.
std::string check_output_directory(const IdentificationFileOptions& o, const std::string& command);

/// check_output_directory(), then the directory created if missing.
std::string make_output_directory(const IdentificationFileOptions& o, const std::string& command);

}  // namespace ahtsim::cli
