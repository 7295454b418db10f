#include "ahtsim/cli/identification_options.h"

#include <filesystem>

#include "ahtsim/error.h"

namespace ahtsim::cli {

void add_identification_file_options(CLI::App& c, IdentificationFileOptions& o, const std::string& command) {
  c.add_option("file", o.file, "Identification file (.toml)")->required()->check(CLI::ExistingFile);
  c.add_option("--out", o.out, "Output directory (default ahtsim-out/" + command + "/<file stem>)");
  c.add_option("--threads", o.threads, "Threads (default: the file's fit.threads, 0 = every core)")->check(CLI::Range(0, 1024));
}

std::string check_output_directory(const IdentificationFileOptions& o, const std::string& command) {
  namespace fs = std::filesystem;
  const std::string dir = o.out.empty() ? "ahtsim-out/" + command + "/" + fs::path(o.file).stem().string() : o.out;
  std::error_code ec;
  // The nearest existing path on the way to dir must be a directory.
  for (fs::path p = fs::path(dir); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec))
        throw Error("--out " + dir + ": " + (p == fs::path(dir) ? "is an existing file" : p.string() + " is a file") +
                    ", not a directory");
      break;
    }
    if (p == p.parent_path()) break;
  }
  return dir;
}

std::string make_output_directory(const IdentificationFileOptions& o, const std::string& command) {
  const std::string dir = check_output_directory(o, command);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error("--out " + dir + ": cannot create the output directory (" + ec.message() + ")");
  return dir;
}

}  // namespace ahtsim::cli
