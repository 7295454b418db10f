// Writes the mesh seeds that the shared data lacks (fuzz/seeds.sh): every .vtp data layout
// the reader knows (ASCII; base64 binary; raw and base64 appended; each binary layout also
// zlib-compressed, with UInt32 and UInt64 headers) of a tetrahedron and of each mesh given,
// and the tetrahedron as .obj. Written by ahtsim's own writers, which tests/io/mesh_file_test
// checks against the reader.
//   make_seeds OUT_FOLDER [MESH.vtp|MESH.obj ...]
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "ahtsim/io/mesh_file.h"
#include "ahtsim/io/obj_mesh.h"
#include "ahtsim/io/vtp_mesh.h"

namespace {

ahtsim::anatomy::TriangleMesh tetrahedron() {
  ahtsim::anatomy::TriangleMesh m;
  m.vertices_m.resize(3, 4);
  m.vertices_m << 0, 1, 0, 0,  //
      0, 0, 1, 0,              //
      0, 0, 0, 1;
  m.triangles.resize(3, 4);
  m.triangles << 0, 0, 0, 1,  //
      2, 1, 3, 2,             //
      1, 3, 2, 3;
  m.source = "tetrahedron";
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ahtsim::io;
  if (argc < 2) {
    std::fprintf(stderr, "usage: make_seeds OUT_FOLDER [MESH ...]\n");
    return 2;
  }
  try {
    const std::string out = argv[1];
    std::vector<std::pair<std::string, ahtsim::anatomy::TriangleMesh>> meshes{{"tetrahedron", tetrahedron()}};
    for (int i = 2; i < argc; ++i) {
      std::string name = argv[i];
      name = name.substr(name.rfind('/') + 1);
      meshes.emplace_back(name.substr(0, name.rfind('.')), read_mesh(argv[i]));
    }
    const std::pair<const char*, VtpDataFormat> formats[] = {{"ascii", VtpDataFormat::kAscii},
                                                             {"binary", VtpDataFormat::kBinary},
                                                             {"appended-raw", VtpDataFormat::kAppendedRaw},
                                                             {"appended-base64", VtpDataFormat::kAppendedBase64}};
    for (const auto& [name, mesh] : meshes) {
      for (const auto& [format_name, format] : formats)
        for (bool zlib : {false, true})
          for (bool uint64 : {false, true}) {
            if (format == VtpDataFormat::kAscii && (zlib || uint64)) continue;
            const std::string file = out + "/" + name + "-" + format_name + (zlib ? "-zlib" : "") + (uint64 ? "-u64" : "") + ".vtp";
            write_vtp_mesh(file, mesh, VtpWriteOptions{format, zlib, uint64});
          }
    }
    write_obj_mesh(out + "/tetrahedron.obj", tetrahedron());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
