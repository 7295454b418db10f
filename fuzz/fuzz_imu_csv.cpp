// libFuzzer harness: IMU recordings in CSV, with the unit conversions and time window of a
// column mapping (io/imu_csv.h, parse_imu_csv; fuzz/README.md). The mapping is the one of
// examples/imu/lamb1-shake.toml, whose recording seeds this harness.
#include "fuzz_input.h"
#include "ahtsim/io/imu_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = ahtsim::fuzz::as_text(data, size);
  return ahtsim::fuzz::run([&] {
    ahtsim::io::ImuCsvMapping mapping;
    mapping.columns = {{"ax", "a_x", "m/s^2", false}, {"az", "a_z", "", true}};
    mapping.window_start_s = 0.6;
    mapping.window_end_s = 3.9;
    ahtsim::io::parse_imu_csv(text, ahtsim::fuzz::origin("fuzz-input.csv"), mapping);
  });
}
