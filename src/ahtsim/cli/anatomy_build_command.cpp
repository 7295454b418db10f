// `ahtsim anatomy build`: an ahtsim model file from a build file of bone meshes and landmarks
// (SPEC §10): frames, inertia, FSU joints, optional subject scaling; every derived number
// carries its source in the model file.
#include <iostream>
#include <memory>

#include "ahtsim/cli/anatomy_commands.h"
#include "ahtsim/cli/anatomy_print.h"
#include "ahtsim/io/model_file.h"

namespace ahtsim::cli {
namespace {

struct BuildOptions {
  std::string file;
  std::string out;
  std::string json;
};

void run(const BuildOptions& o) {
  const io::AnatomyBuildResult r = io::build_model_from_file(o.file);
  print_frames(std::cout, r.build);
  print_bodies(std::cout, r.build);
  if (r.scaling) print_scaling(std::cout, r.build, *r.scaling);
  io::write_model_file(r.model, o.out);
  std::cout << "wrote model '" << r.model.name << "' to " << o.out << "\n";
  if (!o.json.empty()) {
    write_json_file(o.json, build_json(r, o.out));
    std::cout << "wrote " << o.json << "\n";
  }
}

}  // namespace

void add_anatomy_build(CLI::App& anatomy) {
  auto o = std::make_shared<BuildOptions>();
  CLI::App* c = anatomy.add_subcommand("build", "Build an ahtsim model file from bone meshes and landmarks");
  c->footer(
      "Examples:\n"
      "  ahtsim anatomy build examples/anatomy/adult-C3-C7.toml --out adult-C3-C7.toml\n"
      "  ahtsim model show adult-C3-C7.toml && ahtsim simulate --model adult-C3-C7.toml --out out/c3c7\n"
      "FILE: docs/anatomy-build-format.md. The model file is written atomically.");
  c->add_option("file", o->file, "Anatomy build file")->required()->check(CLI::ExistingFile);
  c->add_option("--out", o->out, "Model file to write")->required();
  c->add_option("--json", o->json, "Write frames, mass properties, method comparison and scaling as JSON");
  c->callback([o] { run(*o); });
}

}  // namespace ahtsim::cli
