// `ahtsim imu analyze FILE|SETUP.toml`: spectrum, fundamental, per-cycle extrema and contact peaks of an
// IMU recording (thesis Tables 5.1, 5.2); JSON, a table and an HTML page.
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "ahtsim/cli/commands.h"
#include "ahtsim/error.h"
#include "ahtsim/io/imu_analysis_setup.h"
#include "ahtsim/tools/imu_analyze_tool.h"

namespace ahtsim::cli {
namespace {

// Every option is kept apart from the tool options so that, beside a setup file, only the
// options actually given override it.
struct ImuCommandOptions {
  std::string file;  ///< a CSV recording, or a setup file (.toml)
  std::vector<std::string> columns;
  std::string imu;
  std::string time_column = "time", time_unit = "s";
  double from_s = 0, to_s = 0;
  double resample_hz = 0;
  std::vector<double> band;
  std::string reference;
  std::string window = "rectangular";
  PeakCriteria contact = analysis::ImuAnalysisOptions{}.contact;
  std::string json, html, out;
};

bool is_setup_file(const std::string& path) { return std::filesystem::path(path).extension() == ".toml"; }

// The options: the setup file's (its output folder, or ahtsim-out/imu/<stem>), or the
// defaults for a bare recording; then every option given on the command line.
io::ImuAnalysisToolOptions options_of(const ImuCommandOptions& o, const CLI::App& c) {
  io::ImuAnalysisToolOptions s;
  if (is_setup_file(o.file)) {
    const io::ImuAnalysisSetup setup = io::read_imu_analysis_setup(o.file);
    s = setup.options;
    io::write_into_folder(s, setup.output_folder.value_or("ahtsim-out/imu/" + std::filesystem::path(o.file).stem().string()));
  } else {
    s.recording = o.file;
  }
  if (c.count("--column") || c.count("--imu")) s.mapping.columns.clear();
  for (const auto& text : o.columns) s.mapping.columns.push_back(io::parse_imu_column(text, "--column"));
  if (!o.imu.empty())
    for (const auto& col : io::simulated_imu_columns(o.imu)) s.mapping.columns.push_back(col);
  if (s.mapping.columns.empty()) throw Error("imu analyze: give --column (repeatable) or --imu NAME, or a setup file");
  if (c.count("--time-column")) s.mapping.time_column = o.time_column;
  if (c.count("--time-unit")) s.mapping.time_unit = o.time_unit;
  if (c.count("--from")) s.mapping.window_start_s = o.from_s;
  if (c.count("--to")) s.mapping.window_end_s = o.to_s;
  if (c.count("--resample")) s.analysis.resample_hz = o.resample_hz;
  if (!o.band.empty()) {
    if (o.band.size() != 2) throw Error("--band: expected LOW,HIGH (Hz)");
    s.analysis.band_low_hz = o.band[0];
    s.analysis.band_high_hz = o.band[1];
  }
  if (c.count("--reference")) s.analysis.reference_channel = o.reference;
  if (c.count("--window")) s.analysis.window = o.window == "hann" ? SpectralWindow::kHann : SpectralWindow::kRectangular;
  if (c.count("--contact-height")) s.analysis.contact.min_height = o.contact.min_height;
  if (c.count("--contact-prominence")) s.analysis.contact.min_prominence = o.contact.min_prominence;
  if (c.count("--contact-separation")) s.analysis.contact.min_separation_s = o.contact.min_separation_s;
  if (c.count("--out")) io::write_into_folder(s, o.out);
  if (c.count("--json")) s.json_path = o.json;
  if (c.count("--html")) s.html_path = o.html;
  return s;
}

void run(const ImuCommandOptions& o, const CLI::App& c) {
  const io::ImuAnalysisToolOptions s = options_of(o, c);
  std::cerr << "analysing " << s.recording << " ...\n";
  const tools::ImuAnalysisToolRun r = tools::run_imu_analysis_tool(s);
  std::cout << tools::format_imu_analysis_text(r.analysis);
  for (const auto& f : r.written) std::cout << "wrote " << f << "\n";
}

}  // namespace

void add_imu_command(CLI::App& app) {
  CLI::App* imu = app.add_subcommand("imu", "IMU recordings: analysis of shaking measurements");
  imu->require_subcommand(1);
  auto o = std::make_shared<ImuCommandOptions>();
  CLI::App* c = imu->add_subcommand(
      "analyze", "Amplitude spectra, fundamental frequency, per-cycle maxima/minima and contact peaks of |a|");
  c->footer(
      "Input: a CSV recording (header of column names, optional '[unit]' per name, '#' comments; see\n"
      "io/imu_csv.h). Each --column maps a file column to a channel and states its unit:\n"
      "  CHANNEL=COLUMN[UNIT]  or  COLUMN[UNIT]  or  COLUMN (unit from the header);\n"
      "  CHANNEL=-COLUMN[UNIT] negates it (an axis mounted the other way round)\n"
      "  units: m/s^2, g (9.80665 m/s^2), rad/s, deg/s; converted to SI.\n"
      "--imu NAME takes the six columns NAME_accel_x/y/z, NAME_gyro_x/y/z of an `ahtsim simulate` output.\n"
      "Or a setup file (.toml, format ahtsim-imu-analysis/1; docs/imu-analysis.md): the recording, its\n"
      "channels and every setting, paths relative to the setup file; outputs go to its [output] folder\n"
      "(default ahtsim-out/imu/<setup stem>) as imu-analysis.json and imu-analysis.html. Options given\n"
      "beside it override it (--column / --imu replace its channels).\n"
      "The fundamental is the largest spectral peak in --band of the reference channel (default: the\n"
      "gyroscope channel with the largest in-band peak); cycles are split at the upward zero crossings of\n"
      "each channel's fundamental component; |a| sums every acceleration channel.\n"
      "The defaults of --band and --contact-* are [assumption]s (docs/imu-analysis.md): the band holds\n"
      "manual shaking (1-5 Hz, thesis Ch. 6); the contact criteria suit the thesis's lamb data (contact\n"
      "peaks 200-250 m/s^2, motion peaks below about 160 m/s^2, Table 5.2). The values used are in the\n"
      "JSON (fundamental.band_hz, acceleration_magnitude.criteria).\n"
      "Examples:\n"
      "  ahtsim imu analyze examples/imu/lamb1-shake.toml\n"
      "  ahtsim imu analyze examples/imu/lamb1-shake.toml --from 1.5 --band 1,4 --out out/lamb1-imu\n"
      "  ahtsim imu analyze lamb5.csv --time-column t --time-unit ms --column 'ax=acc_x[g]' \\\n"
      "      --column 'ay=acc_y[g]' --column 'az=acc_z[g]' --column 'wy=gyr_y[deg/s]' --resample 100 \\\n"
      "      --from 12 --to 20 --json lamb5-imu.json --html lamb5-imu.html\n"
      "  ahtsim simulate --model lamb1 --frequency 1.8 --out out/lamb1\n"
      "  ahtsim imu analyze out/lamb1/timeseries.csv --imu head_imu --from 1 --html out/lamb1/imu.html");
  c->add_option("FILE", o->file, "IMU recording (CSV) or setup file (.toml)")->required()->check(CLI::ExistingFile);
  c->add_option("--column", o->columns, "CHANNEL=COLUMN[UNIT] (repeatable)");
  c->add_option("--imu", o->imu, "Simulated IMU name: its six recorder columns");
  c->add_option("--time-column", o->time_column, "Name of the time column")->capture_default_str();
  c->add_option("--time-unit", o->time_unit, "Unit of the time column: s or ms")
      ->check(CLI::IsMember({"s", "ms"}))->capture_default_str();
  c->add_option("--from", o->from_s, "Window start (s, in the file's time)");
  c->add_option("--to", o->to_s, "Window end (s)");
  c->add_option("--resample", o->resample_hz, "Resample (anti-aliased) to this rate first (Hz), e.g. 100")
      ->check(CLI::PositiveNumber);
  c->add_option("--band", o->band, fmt::format("Plausible band of the fundamental LOW,HIGH (Hz); default {},{}",
                                                analysis::ImuAnalysisOptions{}.band_low_hz, analysis::ImuAnalysisOptions{}.band_high_hz))->delimiter(',');
  c->add_option("--reference", o->reference, "Channel whose spectral peak defines the fundamental");
  c->add_option("--window", o->window, "Spectral window: rectangular (the thesis's plain FFT) or hann")
      ->check(CLI::IsMember({"rectangular", "hann"}))->capture_default_str();
  c->add_option("--contact-height", o->contact.min_height, "Contact peaks: minimum |a| (m/s^2)")->capture_default_str();
  c->add_option("--contact-prominence", o->contact.min_prominence, "Contact peaks: minimum prominence (m/s^2)")
      ->capture_default_str();
  c->add_option("--contact-separation", o->contact.min_separation_s, "Contact peaks: minimum spacing (s)")
      ->capture_default_str();
  c->add_option("--json", o->json, "Write the analysis as JSON here");
  c->add_option("--html", o->html, "Write the HTML page (spectra, time series, marked peaks) here");
  c->add_option("--out", o->out, "Write imu-analysis.json and imu-analysis.html into this folder");
  c->callback([o, c] { run(*o, *c); });
}

}  // namespace ahtsim::cli
