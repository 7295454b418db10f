// `ahtsim identify FILE`: parameter identification from sensor data (SPEC §9), and
// `ahtsim identify FILE --synthesize`: write the synthetic data an example file describes.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "ahtsim/cli/commands.h"
#include "ahtsim/cli/identification_options.h"
#include "ahtsim/tools/fit_animation.h"
#include "ahtsim/tools/identify_tool.h"
#include "ahtsim/io/identification_result_file.h"
#include "ahtsim/tools/synthetic.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/identification_file.h"
#include "ahtsim/report/fit_report.h"

namespace ahtsim::cli {
namespace {

struct IdentifyOptions : IdentificationFileOptions {
  bool synthesize = false;
};

void run(const IdentifyOptions& o) {
  const identify::Identification id = io::read_identification_file(o.file);
  if (o.synthesize) {
    for (const std::string& p : tools::write_synthetic_data(id)) std::cout << "wrote " << p << " (synthetic)\n";
    return;
  }
  check_output_directory(o, "identify");
  std::cerr << fmt::format("identify '{}': {} parameters, {} starts\n", id.name, id.parameters.size(), id.starts());
  const identify::IdentificationResult r = tools::run_identification(
      id, [](int s, int it, double F) { std::cerr << fmt::format("\r  start {} iteration {:>3}: F = {:<14.8g}", s + 1, it, F) << std::flush; },
      o.threads);
  std::cerr << "\n";
  io::print_result_table(std::cout, r);
  const std::string motion = tools::fit_animations_html(id, r);  // before anything is written
  const std::string dir = make_output_directory(o, "identify");
  io::write_file_atomically(dir + "/result.json", io::format_result_json(r));
  io::write_file_atomically(dir + "/fit.html", report::format_fit_report(r, motion));
  io::write_file_atomically(dir + "/channels.csv", io::format_channels_csv(r));
  std::cout << "\nwrote " << dir << "/result.json, " << dir << "/fit.html, " << dir << "/channels.csv\n";
}

}  // namespace

void add_identify_command(CLI::App& app) {
  auto o = std::make_shared<IdentifyOptions>();
  CLI::App* c = app.add_subcommand("identify", "Identify model parameters from measured base motion and IMU data, or head markers under a measured head load (Ceres, multi-start)");
  c->footer("Examples:\n"
            "  ahtsim identify examples/identify/phantom-200g.toml --out out/phantom-200g\n"
            "  ahtsim identify examples/identify/lamb1.toml --threads 2\n"
            "  ahtsim identify examples/identify/lamb-quasistatic.toml   # markers under a measured head load (Eq. 4.8)\n"
            "  ahtsim identify examples/identify/phantom-200g.toml --synthesize   # rewrite its synthetic data\n"
            "Outputs: DIR/result.json (fit, spread over starts, metrics, identifiability, CIs), DIR/fit.html, DIR/channels.csv\n"
            "The identification file format: docs/identification.md.");
  add_identification_file_options(*c, *o, "identify");
  c->add_flag("--synthesize", o->synthesize,
              "Write the synthetic base motion and recording of the file's [synthetic] recipe (to the files it names) and stop");
  c->callback([o] { run(*o); });
}

}  // namespace ahtsim::cli
