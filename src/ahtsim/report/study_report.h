#pragma once
// The study report (SPEC §7, §8): one self-contained HTML file with the α–ω scatter and
// the injury regions (thesis Figs 6.7, 6.9, 6.14), the CDFs with threshold lines (Figs 6.8,
// 6.10), the sensitivity factors (Fig 6.11), the split by frequency and contact stiffness
// (Fig 6.12), the convergence traces (Fig D.1), the kinetic filter's effect, provenance and
// the thresholds' caveat.
#include <string>

#include "ahtsim/study/store.h"
#include "ahtsim/study/study_summary.h"

namespace ahtsim::report {

/// `after_scatter_html`: a section placed after the α–ω scatter (the worst trials' animations,
/// report/study_animations.h), or nothing.
std::string format_study_report(const study::Store& store, const study::StudySummary& summary,
                                const std::string& after_scatter_html = "");

}  // namespace ahtsim::report
