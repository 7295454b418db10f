#include "ahtsim/cli/identification_options.h"

#include <filesystem>

namespace ahtsim::cli {

void add_identification_file_options(CLI::App& c, IdentificationFileOptions& o, const std::string& command) {
  c.add_option("file", o.file, "Identification file (.toml)")->required()->check(CLI::ExistingFile);
  c.add_option("--out", o.out, "Output directory (default ahtsim-out/" + command + "/<file stem>)");
  c.add_option("--threads", o.threads, "Threads (default: the file's fit.threads, 0 = every core)")->check(CLI::Range(0, 1024));
}

std::string make_output_directory(const IdentificationFileOptions& o, const std::string& command) {
  const std::string dir =
      o.out.empty() ? "ahtsim-out/" + command + "/" + std::filesystem::path(o.file).stem().string() : o.out;
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace ahtsim::cli
