// libFuzzer harness: OpenSim .osim models (io/osim/osim_reader.h, parse_osim) (fuzz/README.md).
#include "fuzz_input.h"
#include "ahtsim/io/osim/osim_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = ahtsim::fuzz::as_text(data, size);
  return ahtsim::fuzz::run([&] { ahtsim::io::parse_osim(text, ahtsim::fuzz::origin("fuzz-input.osim")); });
}
