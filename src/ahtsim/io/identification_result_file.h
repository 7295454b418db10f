#pragma once
// Outputs of an identification: the result as JSON (fit per start, spread, metrics,
// identifiability, CIs, correlations, provenance), the human-readable table, and the files
// of `ahtsim identify` (result.json, fit.html via report/fit_report.h, channels.csv), each
// written atomically.
#include <ostream>
#include <string>
#include <vector>

#include "ahtsim/identify/identification_result.h"

namespace ahtsim::io {

std::string format_result_json(const identify::IdentificationResult& r);
void print_result_table(std::ostream& out, const identify::IdentificationResult& r);
/// measured and simulated (first start, optimum) channels on the data times, as CSV.
std::string format_channels_csv(const identify::IdentificationResult& r);

}  // namespace ahtsim::io
