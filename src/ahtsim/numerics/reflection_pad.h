#pragma once
// Padding of a sampled signal by odd (point) reflection about its end samples, as OpenSim's
// Signal::Pad / Storage::pad do before filtering (opensim-core OpenSim/Common/Signal.cpp):
//     before: s_{−k} = 2 x_0 − x_k,          k = 1 … n,
//     after:  s_{N−1+k} = 2 x_{N−1} − x_{N−1−k},
// which keeps the value and the slope continuous at both ends. Storage::pad pads the time
// column the same way, so equally spaced times stay equally spaced. The InverseDynamicsTool
// pads by N/2 (integer division) samples.
#include <cstddef>
#include <vector>

namespace ahtsim {

/// `values` with `count` reflected samples before and after. Throws ahtsim::Error unless
/// 0 ≤ count < values.size() (OpenSim allows count = N, which would reflect about a sample
/// that is not there; here at most N − 1 are available).
std::vector<double> pad_by_odd_reflection(const std::vector<double>& values, size_t count);

}  // namespace ahtsim
