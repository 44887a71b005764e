// The zero-phase Butterworth low-pass: its design against the closed-form Butterworth response
// of the bilinear transform, and filtfilt() on signals whose filtered form is known.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "pantosim/analysis/filters.hpp"
#include "pantosim/error.hpp"
#include "support/errors.hpp"
#include "support/source_tree.hpp"

namespace pantosim {
namespace {

using test::key_of;
using test::kPi;
constexpr double kRate = 1000.0;  // Hz: histories sampled every 1 ms step, as the thesis runs

/// |H(f)| of an order-N digital Butterworth made by the pre-warped bilinear transform.
double butterworth_gain(int order, double cutoff, double rate, double f) {
  const double ratio = std::tan(kPi * f / rate) / std::tan(kPi * cutoff / rate);
  return 1.0 / std::sqrt(1.0 + std::pow(ratio, 2.0 * order));
}

std::vector<double> sine(double frequency, double amplitude, int n, double rate = kRate,
                         double phase = 0.0) {
  std::vector<double> x(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    x[static_cast<size_t>(k)] = amplitude * std::sin(2.0 * kPi * frequency * k / rate + phase);
  }
  return x;
}

/// Least-squares fit y ~ a sin(w t) + b cos(w t) over samples [first, last): amplitude and
/// phase (rad) relative to sin(w t).
struct SineFit {
  double amplitude;
  double phase;
};
SineFit fit_sine(const std::vector<double>& y, double frequency, int first, int last,
                 double rate = kRate) {
  double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0;
  for (int k = first; k < last; ++k) {
    const double w = 2.0 * kPi * frequency * k / rate;
    const double s = std::sin(w), c = std::cos(w), v = y[static_cast<size_t>(k)];
    ss += s * s;
    cc += c * c;
    sc += s * c;
    ys += v * s;
    yc += v * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det;
  const double b = (yc * ss - ys * sc) / det;
  return {std::hypot(a, b), std::atan2(b, a)};
}

TEST(Filters, SectionsGiveTheClosedFormButterworthResponse) {
  for (int order = 1; order <= 8; ++order) {
    const LowPassFilter f = design_butterworth_lowpass(order, 20.0, kRate);
    EXPECT_EQ(f.sections.size(), static_cast<size_t>((order + 1) / 2)) << order;
    for (double freq : {0.0, 1.0, 5.0, 10.0, 19.0, 20.0, 21.0, 40.0, 60.0, 150.0, 400.0}) {
      const double expected = butterworth_gain(order, 20.0, kRate, freq);
      EXPECT_NEAR(filter_gain(f, freq), expected, 1e-9 * std::max(1.0, 1.0 / expected) * expected)
          << "order " << order << ", " << freq << " Hz";
    }
  }
}

TEST(Filters, DcGainIsOneAndTheCutoffIsMinus3DbPerPass) {
  for (int order : {1, 2, 4, 6}) {
    const LowPassFilter f = design_butterworth_lowpass(order, 20.0, kRate);
    EXPECT_NEAR(filter_gain(f, 0.0), 1.0, 1e-12);
    EXPECT_NEAR(filter_gain(f, 20.0), 1.0 / std::sqrt(2.0), 1e-12);
    // A constant passes the forward-backward filter unchanged, ends included.
    const std::vector<double> y = filtfilt(f, std::vector<double>(500, 123.4));
    for (double v : y) EXPECT_NEAR(v, 123.4, 1e-9);
  }
}

TEST(Filters, ForwardBackwardHalvesTheAmplitudeAtTheCutoff) {
  // -3 dB each way = -6 dB in all: |H(fc)|^2 = 1/2.
  const LowPassOptions options;  // 4th order, 20 Hz
  const std::vector<double> y = zero_phase_lowpass(sine(20.0, 1.0, 4000), kRate, options);
  const SineFit fit = fit_sine(y, 20.0, 1000, 3000);
  EXPECT_NEAR(fit.amplitude, 0.5, 1e-3);
  EXPECT_NEAR(fit.phase, 0.0, 1e-6);
}

TEST(Filters, FiveHertzPassesWithoutPhaseLag) {
  const std::vector<double> x = sine(5.0, 30.0, 3000, kRate, 0.4);
  const std::vector<double> y = zero_phase_lowpass(x, kRate);
  const SineFit in = fit_sine(x, 5.0, 500, 2500);
  const SineFit out = fit_sine(y, 5.0, 500, 2500);
  EXPECT_LT(std::abs(out.amplitude / in.amplitude - 1.0), 0.01);
  EXPECT_NEAR(out.phase, in.phase, 1e-6);  // zero phase: no lag at all
  // Sample by sample, away from the ends and at them (odd-reflection padding).
  for (size_t k = 0; k < x.size(); ++k) EXPECT_NEAR(y[k], x[k], 0.01 * 30.0) << k;
  // A single causal pass lags by its group delay (about 20 ms at 5 Hz here).
  const std::vector<double> causal = filter_forward(design_butterworth_lowpass(4, 20.0, kRate), x);
  EXPECT_LT(fit_sine(causal, 5.0, 500, 2500).phase - in.phase, -0.5);
}

TEST(Filters, SixtyHertzIsAttenuatedAsTheOrderPredicts) {
  for (int order : {2, 4, 6}) {
    LowPassOptions options;
    options.order = order;
    const std::vector<double> y = zero_phase_lowpass(sine(60.0, 1.0, 4000), kRate, options);
    const double expected = std::pow(butterworth_gain(order, 20.0, kRate, 60.0), 2);
    const SineFit fit = fit_sine(y, 60.0, 1000, 3000);
    EXPECT_NEAR(fit.amplitude / expected, 1.0, 0.01) << "order " << order;
  }
  // 4th order, twice: 1 / (1 + (tan(0.06 pi) / tan(0.02 pi))^8), about -77 dB.
  EXPECT_NEAR(20.0 * std::log10(std::pow(butterworth_gain(4, 20.0, kRate, 60.0), 2)), -77.1, 0.1);
}

TEST(Filters, StepHasNoLagAtMidStep) {
  // Step between samples 999 and 1000: a zero-phase filter's response is antisymmetric about
  // the step, crossing half height there (a causal filter would cross it ~20 ms later).
  std::vector<double> x(2000, 0.0);
  for (size_t k = 1000; k < x.size(); ++k) x[k] = 1.0;
  const std::vector<double> y = zero_phase_lowpass(x, kRate);
  EXPECT_LT(y[999], 0.5);
  EXPECT_GT(y[1000], 0.5);
  EXPECT_NEAR(y[999] + y[1000], 1.0, 1e-9);
  for (int k = 1; k < 200; ++k) {
    EXPECT_NEAR(y[static_cast<size_t>(999 - k)] + y[static_cast<size_t>(1000 + k)], 1.0, 1e-9) << k;
  }
  // Far from the step (and at the ends) the levels are unchanged.
  EXPECT_NEAR(y.front(), 0.0, 1e-9);
  EXPECT_NEAR(y.back(), 1.0, 1e-9);
  const std::vector<double> causal = filter_forward(design_butterworth_lowpass(4, 20.0, kRate), x);
  EXPECT_LT(causal[1010], 0.5);
}

TEST(Filters, OddReflectionKeepsARampStraightToTheEnds) {
  std::vector<double> x(1000);
  for (size_t k = 0; k < x.size(); ++k) x[k] = 50.0 + 0.1 * static_cast<double>(k);
  const std::vector<double> y = zero_phase_lowpass(x, kRate);
  for (size_t k = 0; k < x.size(); ++k) EXPECT_NEAR(y[k], x[k], 1e-3) << k;
}

TEST(Filters, ShortSignals) {
  const LowPassFilter f = design_butterworth_lowpass(4, 20.0, kRate);
  EXPECT_TRUE(filtfilt(f, std::vector<double>{}).empty());
  EXPECT_EQ(filtfilt(f, std::vector<double>{7.0}), std::vector<double>{7.0});
  EXPECT_EQ(filtfilt_padding(f, 10), 9);
  EXPECT_EQ(filtfilt_padding(f, 100000), 150);  // three periods of 20 Hz at 1 kHz
  const std::vector<double> two = filtfilt(f, std::vector<double>{1.0, 1.0});
  EXPECT_NEAR(two[0], 1.0, 1e-12);
  EXPECT_NEAR(two[1], 1.0, 1e-12);
}

TEST(Filters, BadCutoffOrOrderNamesTheKey) {
  EXPECT_EQ(key_of([] { design_butterworth_lowpass(4, 500.0, kRate); }), "filter.cutoff_hz");
  EXPECT_EQ(key_of([] { design_butterworth_lowpass(4, 600.0, kRate); }), "filter.cutoff_hz");
  EXPECT_EQ(key_of([] { design_butterworth_lowpass(4, 0.0, kRate); }), "filter.cutoff_hz");
  EXPECT_EQ(key_of([] { design_butterworth_lowpass(4, -5.0, kRate); }), "filter.cutoff_hz");
  EXPECT_EQ(key_of([] { design_butterworth_lowpass(4, std::nan(""), kRate); }), "filter.cutoff_hz");
  EXPECT_EQ(key_of([] { design_butterworth_lowpass(0, 20.0, kRate); }), "filter.order");
  EXPECT_EQ(key_of([] { design_butterworth_lowpass(kMaxFilterOrder + 1, 20.0, kRate); }),
            "filter.order");
  EXPECT_EQ(key_of([] { design_butterworth_lowpass(4, 20.0, 0.0); }), "filter.sample_rate_hz");
  EXPECT_EQ(key_of([] { zero_phase_lowpass(std::vector<double>(10, 1.0), 30.0); }),
            "filter.cutoff_hz");
  EXPECT_EQ(key_of([] { design_butterworth_lowpass(kMaxFilterOrder, 499.0, kRate); }), "no error");
}

}  // namespace
}  // namespace pantosim
