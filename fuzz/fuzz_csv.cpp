// libFuzzer harness: CSV time series (io/csv_file.h, parse_csv_time_series) (fuzz/README.md).
#include "fuzz_input.h"
#include "ahtsim/io/csv_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = ahtsim::fuzz::as_text(data, size);
  return ahtsim::fuzz::run([&] { ahtsim::io::parse_csv_time_series(text, ahtsim::fuzz::origin("fuzz-input.csv")); });
}
