// libFuzzer harness: Wavefront .obj meshes (io/obj_mesh.h, parse_obj_mesh) (fuzz/README.md).
#include "fuzz_input.h"
#include "ahtsim/io/obj_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = ahtsim::fuzz::as_text(data, size);
  return ahtsim::fuzz::run([&] { ahtsim::io::parse_obj_mesh(text, ahtsim::fuzz::origin("fuzz-input.obj")); });
}
