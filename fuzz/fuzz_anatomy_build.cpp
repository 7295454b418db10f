// libFuzzer harness: anatomy build files, meshes loaded (io/anatomy_build_file.h, read_anatomy_build_input; path-only reader) (fuzz/README.md).
#include "fuzz_input.h"
#include "ahtsim/io/anatomy_build_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = ahtsim::fuzz::as_text(data, size);
  return ahtsim::fuzz::run([&] { const ahtsim::fuzz::TempInput file(text, ".toml"); ahtsim::io::read_anatomy_build_input(file.path()); });
}
