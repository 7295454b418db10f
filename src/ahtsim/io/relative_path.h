#pragma once
// Paths inside ahtsim's setup files (study and identification files) are relative to the
// file that names them, so an example runs from any working directory.
#include <string>

namespace ahtsim::io {

/// `path` resolved against the folder of `origin_file` (absolute paths unchanged).
std::string resolve_against_file(const std::string& path, const std::string& origin_file);

/// A model or shaker reference: a shipped name (no '/', no ".toml") unchanged, else a path
/// resolved like resolve_against_file().
std::string resolve_model_reference(const std::string& ref, const std::string& origin_file);

}  // namespace ahtsim::io
