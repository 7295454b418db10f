// libFuzzer harness: shaker files (io/shaker_file.h, parse_shaker) (fuzz/README.md).
#include "fuzz_input.h"
#include "ahtsim/io/shaker_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = ahtsim::fuzz::as_text(data, size);
  return ahtsim::fuzz::run([&] { ahtsim::io::parse_shaker(text, ahtsim::fuzz::origin("fuzz-input.toml")); });
}
