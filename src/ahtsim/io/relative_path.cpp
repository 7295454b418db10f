#include "ahtsim/io/relative_path.h"

#include <filesystem>

namespace ahtsim::io {

std::string resolve_against_file(const std::string& path, const std::string& origin_file) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  return (std::filesystem::path(origin_file).parent_path() / p).lexically_normal().string();
}

std::string resolve_model_reference(const std::string& ref, const std::string& origin_file) {
  if (ref.find('/') == std::string::npos && ref.find(".toml") == std::string::npos) return ref;  // a shipped name
  return resolve_against_file(ref, origin_file);
}

}  // namespace ahtsim::io
