// Single-sided amplitude spectrum: a known sum of sinusoids (and a constant) gives back its
// amplitudes at its frequencies; the refined peak finds an off-bin frequency.
#include "ahtsim/numerics/spectrum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ahtsim/error.h"
#include "io/temp_file.h"

using ahtsim::amplitude_spectrum;
using ahtsim::find_spectral_peak;
using ahtsim::SpectralWindow;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Tone {
  double amplitude, frequency_hz, phase_rad;
};

std::vector<double> signal(double offset, const std::vector<Tone>& tones, double rate_hz, size_t n) {
  std::vector<double> x(n, offset);
  for (size_t i = 0; i < n; ++i)
    for (const Tone& t : tones) x[i] += t.amplitude * std::sin(2 * kPi * t.frequency_hz * static_cast<double>(i) / rate_hz + t.phase_rad);
  return x;
}

size_t bin_of(const ahtsim::AmplitudeSpectrum& s, double f) { return static_cast<size_t>(std::lround(f / s.resolution_hz)); }

}  // namespace

// 9.81 + 18 sin(2π·1.6 t) + 7 sin(2π·3.2 t + 1) + 2.5 sin(2π·20 t + 2), 250 Hz for 10 s:
// every frequency is a whole number of bins (0.1 Hz), so each bin reads its amplitude and
// every other bin reads (numerically) zero.
TEST(Spectrum, SumOfSinusoidsOnBinsGivesTheirAmplitudes) {
  const std::vector<Tone> tones = {{18, 1.6, 0}, {7, 3.2, 1}, {2.5, 20, 2}};
  const auto s = amplitude_spectrum(signal(9.81, tones, 250, 2500), 250);
  EXPECT_DOUBLE_EQ(s.resolution_hz, 0.1);
  ASSERT_EQ(s.amplitude.size(), 1251u);
  EXPECT_NEAR(s.frequency_hz.back(), 125.0, 1e-12);
  EXPECT_NEAR(s.amplitude[0], 9.81, 1e-10);
  for (const Tone& t : tones) {
    EXPECT_NEAR(s.frequency_hz[bin_of(s, t.frequency_hz)], t.frequency_hz, 1e-12);
    EXPECT_NEAR(s.amplitude[bin_of(s, t.frequency_hz)], t.amplitude, 1e-10) << t.frequency_hz;
  }
  double others = 0;
  for (size_t k = 1; k < s.amplitude.size(); ++k)
    if (k != 16 && k != 32 && k != 200) others = std::max(others, s.amplitude[k]);
  EXPECT_LT(others, 1e-10);
  const auto p = find_spectral_peak(s, 0.5, 10);
  EXPECT_EQ(p.bin, 16u);
  EXPECT_NEAR(p.frequency_hz, 1.6, 1e-9);  // symmetric neighbours (both ~0): no shift
}

// The Nyquist bin and an odd length: a ±1 alternating sequence is a cosine at f_s/2 of
// amplitude 1, read once (not doubled).
TEST(Spectrum, NyquistBinIsNotDoubled) {
  std::vector<double> x(8);
  for (size_t i = 0; i < x.size(); ++i) x[i] = i % 2 ? -1.0 : 1.0;
  const auto s = amplitude_spectrum(x, 100);
  EXPECT_NEAR(s.amplitude.back(), 1.0, 1e-14);
  const auto odd = amplitude_spectrum(signal(0, {{3, 10, 0.4}}, 90, 9), 90);
  EXPECT_EQ(odd.amplitude.size(), 5u);
  EXPECT_NEAR(odd.amplitude[1], 3, 1e-12);
}

// Off-bin tones (1.73 Hz and 2.41 Hz, 0.1 Hz bins): with the Hann window the refined peak
// finds the frequency within 0.01 Hz (a tenth of a bin) and the amplitude within 2 %; the
// Hann window's coherent gain is accounted for, so an on-bin tone reads exactly.
TEST(Spectrum, HannWindowRefinedPeakFindsOffBinTones) {
  for (double f : {1.73, 2.41}) {
    const auto s = amplitude_spectrum(signal(5, {{12, f, 0.7}}, 250, 2500), 250, SpectralWindow::kHann);
    const auto p = find_spectral_peak(s, 0.5, 8);
    EXPECT_NEAR(p.frequency_hz, f, 0.01) << f;
    EXPECT_NEAR(p.amplitude, 12, 0.02 * 12) << f;
    EXPECT_LT(std::fabs(p.frequency_hz - f), std::fabs(p.bin_frequency_hz - f) + 1e-12);  // refinement helps
  }
  const auto on = amplitude_spectrum(signal(0, {{4, 2.0, 0.2}}, 250, 2500), 250, SpectralWindow::kHann);
  EXPECT_NEAR(on.amplitude[20], 4, 1e-10);
}

// Rectangular window (the thesis's plain FFT): Jacobsen's estimator finds off-bin tones
// within 0.003 Hz (0.03 bin) and corrects the scalloping loss of the amplitude to 1 %,
// where the largest bin alone is up to 0.05 Hz off and up to 36 % low.
TEST(Spectrum, RectangularWindowRefinedPeakFindsOffBinTones) {
  for (double f : {1.73, 2.08, 2.45}) {
    const auto s = amplitude_spectrum(signal(9.81, {{12, f, 0.7}}, 250, 2500), 250);
    const auto p = find_spectral_peak(s, 0.5, 8);
    EXPECT_NEAR(p.frequency_hz, f, 0.003) << f;
    EXPECT_NEAR(p.amplitude, 12, 0.01 * 12) << f;
  }
}

// The band limits the search: a larger peak outside the band is ignored.
TEST(Spectrum, PeakSearchStaysInTheBand) {
  const auto s = amplitude_spectrum(signal(0, {{5, 1.5, 0}, {50, 12, 0}}, 250, 2500), 250);
  EXPECT_NEAR(find_spectral_peak(s, 0.5, 8).frequency_hz, 1.5, 1e-9);
  EXPECT_NE(ahtsim_test::error_of([&] { find_spectral_peak(s, 0.01, 0.05); }).find("no frequency bin"), std::string::npos);
}

TEST(Spectrum, BadInputIsAnError) {
  EXPECT_NE(ahtsim_test::error_of([] { amplitude_spectrum({1.0}, 100); }).find("at least 2"), std::string::npos);
  EXPECT_NE(ahtsim_test::error_of([] { amplitude_spectrum({1.0, NAN}, 100); }).find("sample 2"), std::string::npos);
  EXPECT_NE(ahtsim_test::error_of([] { amplitude_spectrum({1.0, 2.0}, -1); }).find("rate"), std::string::npos);
}
