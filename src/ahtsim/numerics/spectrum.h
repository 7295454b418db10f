#pragma once
// Single-sided amplitude spectrum and spectral peaks (thesis §5.3.1, Table 5.1:
// "the single-sided amplitude spectrum" of each IMU channel and its fundamental frequency).
//
// For N samples x_n at rate f_s, an optional window w_n (rectangular: w = 1, the thesis's
// plain FFT; or Hann: w_n = 0.5 − 0.5 cos(2πn/N), periodic form) and the DFT
// X_k = Σ_n w_n x_n e^{−2πikn/N} (FFTW3's r2c transform), the spectrum is
//     f_k = k f_s / N,  A_k = c_k |X_k| / Σ_n w_n,   k = 0 … ⌊N/2⌋,
// c_0 = 1 (the mean), c_{N/2} = 1 for even N (the Nyquist bin), c_k = 2 otherwise. So a
// sinusoid a sin(2π f t + φ) with f on a bin reads A = a exactly (in the signal's unit), and
// a constant reads its value at f = 0; off a bin the peak is lower (scalloping: at most
// 36 % with the rectangular window, 15 % with Hann) and leaks into neighbouring bins.
//
// Peak refinement (the frequency between bins), by window:
//  - rectangular: Jacobsen's estimator on the complex DFT with Candan's bias correction
//    (E. Jacobsen & P. Kootsookos, IEEE Signal Processing Magazine 24(3), 2007; Ç. Candan,
//    IEEE Signal Processing Letters 18(6), 2011):
//        δ = tan(π/N)/(π/N) · Re[(X_{k−1} − X_{k+1}) / (2X_k − X_{k−1} − X_{k+1})],
//    and the height A_k · πδ/sin(πδ) (the Dirichlet kernel's main lobe);
//  - Hann: a parabola through the natural logarithms of the three amplitudes (Gaussian
//    interpolation, within a few hundredths of a bin for this window):
//        δ = ½ (ln A_{k−1} − ln A_{k+1}) / (ln A_{k−1} − 2 ln A_k + ln A_{k+1}),
//    and the height exp(ln A_k − ¼ (ln A_{k−1} − ln A_{k+1}) δ).
// f = f_k + δ f_s/N with |δ| ≲ ½. Both are exact or nearly so for one tone; with several
// tones or harmonics close by, leakage biases them (a longer record helps).
#include <complex>
#include <cstddef>
#include <vector>

namespace ahtsim {

enum class SpectralWindow { kRectangular, kHann };

struct AmplitudeSpectrum {
  std::vector<double> frequency_hz;  ///< f_k = k f_s / N
  std::vector<double> amplitude;     ///< A_k, in the signal's unit
  double resolution_hz = 0;          ///< f_s / N
  SpectralWindow window = SpectralWindow::kRectangular;
  size_t samples = 0;                          ///< N
  std::vector<std::complex<double>> dft;       ///< X_k / Σ w (for the refinement)
};

/// Throws ahtsim::Error for fewer than 2 samples, a non-finite sample or a bad rate.
/// Calls from several threads are serialised (FFTW's planner is not reentrant).
AmplitudeSpectrum amplitude_spectrum(const std::vector<double>& x, double rate_hz,
                                     SpectralWindow window = SpectralWindow::kRectangular);

struct SpectralPeak {
  size_t bin = 0;
  double bin_frequency_hz = 0;  ///< f_k of the largest bin
  double bin_amplitude = 0;     ///< A_k of the largest bin (what the thesis tabulated)
  double frequency_hz = 0;      ///< refined (see the header comment)
  double amplitude = 0;         ///< refined
};

/// The largest bin with low_hz ≤ f_k ≤ high_hz (f_k > 0), refined (see above) when k ≥ 2,
/// k + 1 exists and both neighbours exceed 1e-9 of it (an exactly on-bin tone keeps its bin). Throws ahtsim::Error when no bin lies in the band.
SpectralPeak find_spectral_peak(const AmplitudeSpectrum& spectrum, double low_hz, double high_hz);

}  // namespace ahtsim
