// libFuzzer harness: IMU-analysis setup files (io/imu_analysis_setup.h,
// parse_imu_analysis_setup; fuzz/README.md).
#include "fuzz_input.h"
#include "ahtsim/io/imu_analysis_setup.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = ahtsim::fuzz::as_text(data, size);
  return ahtsim::fuzz::run(
      [&] { ahtsim::io::parse_imu_analysis_setup(text, ahtsim::fuzz::origin("fuzz-input.toml")); });
}
