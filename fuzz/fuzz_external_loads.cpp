// libFuzzer harness: OpenSim ExternalLoads files (io/osim/external_loads_file.h; path-only reader) (fuzz/README.md).
#include "fuzz_input.h"
#include "ahtsim/io/osim/external_loads_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = ahtsim::fuzz::as_text(data, size);
  return ahtsim::fuzz::run([&] { const ahtsim::fuzz::TempInput file(text, ".xml"); ahtsim::io::osim::read_external_loads(file.path(), "."); });
}
