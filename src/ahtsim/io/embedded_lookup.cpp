#include <algorithm>
#include <filesystem>

#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"

#include "ahtsim/io/embedded_files.h"

namespace ahtsim::io {

const EmbeddedFile* find_embedded(const std::string& folder, const std::string& name) {
  for (const auto& f : embedded_files())
    if (folder == f.folder && name == f.name) return &f;
  return nullptr;
}

std::vector<std::string> embedded_names(const std::string& folder) {
  std::vector<std::string> names;
  for (const auto& f : embedded_files())
    if (folder == f.folder) names.emplace_back(f.name);
  std::sort(names.begin(), names.end());
  return names;
}

NamedText read_shipped_or_file(const std::string& folder, const std::string& name_or_path,
                               const std::string& option) {
  if (const EmbeddedFile* f = find_embedded(folder, name_or_path))
    return {f->text, folder + "/" + f->name + ".toml"};
  std::error_code ec;  // a name the system cannot look up (too long, say) is no file, not an exception
  if (std::filesystem::is_regular_file(name_or_path, ec) && !ec) return {read_text_file(name_or_path), name_or_path};
  std::string known;
  for (const auto& n : embedded_names(folder)) known += (known.empty() ? "" : ", ") + n;
  throw Error(option + " " + name_or_path + ": no shipped " + folder +
              " file has this name and no such file exists (shipped: " + known + ")");
}

}  // namespace ahtsim::io
