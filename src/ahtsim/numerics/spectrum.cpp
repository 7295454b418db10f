#include "ahtsim/numerics/spectrum.h"

#include <fftw3.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>

#include "ahtsim/error.h"

namespace ahtsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// FFTW's planner (fftw_plan_* and fftw_destroy_plan) must not run in two threads at once
// (FFTW 3 manual §5.4, "Thread safety"); executing a plan may. One lock for the process.
std::mutex& fftw_planner_mutex() {
  static std::mutex m;
  return m;
}

std::vector<std::complex<double>> real_dft(std::vector<double> in) {
  const int n = static_cast<int>(in.size());
  std::vector<std::complex<double>> out(in.size() / 2 + 1);
  auto* out_ptr = reinterpret_cast<fftw_complex*>(out.data());
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    plan = fftw_plan_dft_r2c_1d(n, in.data(), out_ptr, FFTW_ESTIMATE);
  }
  if (!plan) throw Error(fmt::format("amplitude spectrum: FFTW could not plan a transform of {} samples", n));
  fftw_execute(plan);
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  fftw_destroy_plan(plan);
  return out;
}

// (δ, height) by Gaussian interpolation of the amplitudes (see the header).
std::optional<std::pair<double, double>> gaussian_refinement(double a, double b, double c) {
  const double la = std::log(a), lb = std::log(b), lc = std::log(c);
  const double curvature = la - 2 * lb + lc;
  if (!(curvature < 0)) return std::nullopt;  // not a local maximum: keep the bin
  const double delta = 0.5 * (la - lc) / curvature;
  if (std::fabs(delta) > 0.5) return std::nullopt;
  return std::make_pair(delta, std::exp(lb - 0.25 * (la - lc) * delta));
}

// (δ, height) by Jacobsen's estimator with Candan's correction (see the header).
std::optional<std::pair<double, double>> jacobsen_refinement(const AmplitudeSpectrum& s, size_t k) {
  const std::complex<double> xm = s.dft[k - 1], x0 = s.dft[k], xp = s.dft[k + 1];
  const std::complex<double> denominator = 2.0 * x0 - xm - xp;
  if (std::abs(denominator) == 0) return std::nullopt;
  const double n = static_cast<double>(s.samples);
  const double delta = std::tan(kPi / n) / (kPi / n) * ((xm - xp) / denominator).real();
  if (!(std::fabs(delta) < 1)) return std::nullopt;  // about ½ at most; a midway tone may read ½ + ε
  const double lobe = delta == 0 ? 1.0 : kPi * delta / std::sin(kPi * delta);
  return std::make_pair(delta, s.amplitude[k] * lobe);
}

}  // namespace

AmplitudeSpectrum amplitude_spectrum(const std::vector<double>& x, double rate_hz, SpectralWindow window) {
  if (!(rate_hz > 0) || !std::isfinite(rate_hz))
    throw Error(fmt::format("amplitude spectrum: sample rate {} Hz is not positive and finite", rate_hz));
  const size_t n = x.size();
  if (n < 2) throw Error(fmt::format("amplitude spectrum: {} sample(s), need at least 2", n));
  std::vector<double> weighted(n);
  double window_sum = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i])) throw Error(fmt::format("amplitude spectrum: sample {} is {}", i + 1, x[i]));
    const double w = window == SpectralWindow::kHann ? 0.5 - 0.5 * std::cos(2 * kPi * static_cast<double>(i) / static_cast<double>(n)) : 1.0;
    weighted[i] = w * x[i];
    window_sum += w;
  }
  const auto X = real_dft(std::move(weighted));
  AmplitudeSpectrum s;
  s.resolution_hz = rate_hz / static_cast<double>(n);
  s.window = window;
  s.samples = n;
  for (size_t k = 0; k < X.size(); ++k) {
    s.dft.push_back(X[k] / window_sum);
    const bool single = k == 0 || (n % 2 == 0 && k == n / 2);
    s.frequency_hz.push_back(static_cast<double>(k) * s.resolution_hz);
    s.amplitude.push_back((single ? 1.0 : 2.0) * std::abs(X[k]) / window_sum);
  }
  return s;
}

SpectralPeak find_spectral_peak(const AmplitudeSpectrum& s, double low_hz, double high_hz) {
  SpectralPeak p;
  bool found = false;
  for (size_t k = 1; k < s.amplitude.size(); ++k) {
    if (s.frequency_hz[k] < low_hz || s.frequency_hz[k] > high_hz) continue;
    if (!found || s.amplitude[k] > p.bin_amplitude) {
      p.bin = k;
      p.bin_amplitude = s.amplitude[k];
      found = true;
    }
  }
  if (!found)
    throw Error(fmt::format("spectral peak: no frequency bin in [{}, {}] Hz (resolution {} Hz, up to {} Hz)",
                            low_hz, high_hz, s.resolution_hz, s.frequency_hz.empty() ? 0.0 : s.frequency_hz.back()));
  p.bin_frequency_hz = s.frequency_hz[p.bin];
  p.frequency_hz = p.bin_frequency_hz;
  p.amplitude = p.bin_amplitude;
  // No refinement at the ends, next to the mean (its bin is not a tone's neighbour) or
  // without the complex coefficients.
  if (p.bin < 2 || p.bin + 1 >= s.amplitude.size() || s.dft.size() != s.amplitude.size()) return p;
  const double a = s.amplitude[p.bin - 1], b = s.amplitude[p.bin], c = s.amplitude[p.bin + 1];
  // Neighbours at rounding level (an exactly on-bin tone) carry no information: keep the bin.
  if (!(std::min(a, c) > 1e-9 * b)) return p;
  const auto refined = s.window == SpectralWindow::kHann ? gaussian_refinement(a, b, c) : jacobsen_refinement(s, p.bin);
  if (!refined) return p;
  p.frequency_hz = p.bin_frequency_hz + refined->first * s.resolution_hz;
  p.amplitude = refined->second;
  return p;
}

}  // namespace ahtsim
