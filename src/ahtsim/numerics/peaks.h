#pragma once
// Peaks of a sampled signal with a height, prominence and separation criterion (the
// contact peaks of the IMU's acceleration magnitude, thesis §5.3.1, Table 5.2).
// The definitions follow SciPy's signal.find_peaks, the common reference:
//  - a peak is a sample higher than its left neighbour and not lower than its right one; a
//    flat top (a saturated sensor reads a plateau) counts once, at its middle sample; the
//    first and last samples are never peaks;
//  - prominence: from the peak go left until a strictly higher sample or the start, and
//    right likewise; each side's base is the lowest sample passed; the prominence is the
//    peak's height above the higher of the two bases (how far it stands out of the signal
//    around it, whatever the baseline);
//  - a peak is kept when its height ≥ min_height and its prominence ≥ min_prominence; then,
//    taking the kept peaks from the highest down, a peak closer than min_separation_s to an
//    already chosen one is dropped.
#include <cstddef>
#include <vector>

namespace ahtsim {

struct PeakCriteria {
  double min_height = 0;        ///< in the signal's unit
  double min_prominence = 0;    ///< in the signal's unit
  double min_separation_s = 0;  ///< between chosen peaks
};

struct Peak {
  size_t index = 0;
  double time_s = 0;
  double value = 0;
  double prominence = 0;
};

/// Peaks of (time_s, y) in time order. Throws ahtsim::Error for mismatched lengths.
std::vector<Peak> find_peaks(const std::vector<double>& time_s, const std::vector<double>& y,
                             const PeakCriteria& criteria);

}  // namespace ahtsim
