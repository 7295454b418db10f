// libFuzzer harness: VTK .vtp meshes: ASCII, base64, raw appended, zlib (io/vtp_mesh.h, parse_vtp_mesh) (fuzz/README.md).
#include "fuzz_input.h"
#include "ahtsim/io/vtp_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = ahtsim::fuzz::as_text(data, size);
  return ahtsim::fuzz::run([&] { ahtsim::io::parse_vtp_mesh(text, ahtsim::fuzz::origin("fuzz-input.vtp")); });
}
