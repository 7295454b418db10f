#pragma once
// Third-order low-pass Butterworth IIR filter run forward and then backward (zero phase), as
// OpenSim's Signal::LowpassIIR does (opensim-core OpenSim/Common/Signal.cpp; used by
// Storage::lowpassIIR, which the InverseDynamicsTool calls for
// lowpass_cutoff_frequency_for_coordinates).
//
// Design (matched to OpenSim): the analogue prototype H(s) = 1 / ((s + 1)(s² + s + 1)) with
// the cutoff prewarped, ω_a = tan(π f_c T), mapped by the bilinear transform; for
// d = (ω_a + 1)(ω_a² + ω_a + 1):
//     b = ω_a³ (1, 3, 3, 1) / d,
//     a = (1, (3ω_a³ + 2ω_a² − 2ω_a − 3)/d, (3ω_a³ − 2ω_a² − 2ω_a + 3)/d, (ω_a − 1)(ω_a² − ω_a + 1)/d),
//     y_i = Σ_k b_k x_{i−k} − Σ_{k≥1} a_k y_{i−k}.
// Start-up (also matched): each pass copies its first three input samples to the output
// unfiltered and applies the recursion from the fourth sample on; the second pass runs on the
// reversed output of the first and its result is reversed back. So the first and last samples
// of the signal are not really filtered: pad the signal first (numerics/reflection_pad.h), as
// OpenSim does. A cutoff at or above half the sampling rate is lowered to 0.49 f_s (OpenSim
// warns and does the same); here it throws instead, so that no silent change happens.
//
// Why ahtsim has its own: no Debian-packaged C++ library wired into ahtsim designs IIR filters
// (FFTW is a transform, Eigen/Ceres are not signal libraries), and matching OpenSim needs its
// exact start-up rule anyway; the design is eight lines.
#include <vector>

namespace ahtsim {

/// The filtered signal (same length). Throws ahtsim::Error for fewer than 4 samples, a step
/// or cutoff that is not positive and finite, or f_c ≥ 1 / (2 step).
std::vector<double> butterworth3_lowpass_forward_backward(const std::vector<double>& signal,
                                                          double step_s, double cutoff_hz);

/// Gain |H(e^{iωT})|² of the forward–backward filter at frequency f (a single pass has the
/// magnitude |H|; the pair applies it twice): 1 / (1 + (tan(π f T)/tan(π f_c T))⁶).
double butterworth3_forward_backward_gain(double frequency_hz, double step_s, double cutoff_hz);

}  // namespace ahtsim
