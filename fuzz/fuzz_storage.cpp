// libFuzzer harness: OpenSim Storage .sto/.mot files (io/sto_file.h, parse_storage) (fuzz/README.md).
#include "fuzz_input.h"
#include "ahtsim/io/sto_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = ahtsim::fuzz::as_text(data, size);
  return ahtsim::fuzz::run([&] { ahtsim::io::parse_storage(text, ahtsim::fuzz::origin("fuzz-input.sto")); });
}
