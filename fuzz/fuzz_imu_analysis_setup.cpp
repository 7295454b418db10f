// libFuzzer harness: IMU-analysis setup files (parse_imu_analysis_setup; fuzz/README.md).
#include "fuzz_input.h"
// The header moves from tools/ to io/ on the per-layer restructuring; either place works.
#if __has_include("ahtsim/io/imu_analysis_setup.h")
#include "ahtsim/io/imu_analysis_setup.h"
#else
#include "ahtsim/tools/imu_analysis_setup.h"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = ahtsim::fuzz::as_text(data, size);
  return ahtsim::fuzz::run([&] {
    using namespace ahtsim;
    tools::parse_imu_analysis_setup(text, fuzz::origin("fuzz-input.toml"));
  });
}
