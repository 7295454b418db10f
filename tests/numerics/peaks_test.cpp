// Peak detection with height, prominence and separation (SciPy find_peaks definitions).
#include "ahtsim/numerics/peaks.h"

#include <gtest/gtest.h>

#include <vector>

using ahtsim::find_peaks;
using ahtsim::PeakCriteria;

namespace {
std::vector<double> times(size_t n) {
  std::vector<double> t(n);
  for (size_t i = 0; i < n; ++i) t[i] = 0.01 * static_cast<double>(i);
  return t;
}
}  // namespace

// Hand-computed: y = 0 5 1 3 2 8 8 8 0 4 0 — peaks at 1 (5), 3 (3), the plateau 5–7 (8, at 6)
// and 9 (4). Prominences: 5 → 5 − max(0, 1) = 4... left base 0, right base (until 8) min 1 → 4;
// 3 → left until 5: base 1, right until 8: base 2 → 1; 8 → bases 0 and 0 → 8; 4 → left until
// 8: base 0, right: 0 → 4.
TEST(Peaks, HandComputedProminencesAndPlateau) {
  const std::vector<double> y = {0, 5, 1, 3, 2, 8, 8, 8, 0, 4, 0};
  const auto all = find_peaks(times(y.size()), y, {});
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].index, 1u);
  EXPECT_DOUBLE_EQ(all[0].prominence, 4);
  EXPECT_EQ(all[1].index, 3u);
  EXPECT_DOUBLE_EQ(all[1].prominence, 1);
  EXPECT_EQ(all[2].index, 6u);
  EXPECT_DOUBLE_EQ(all[2].prominence, 8);
  EXPECT_EQ(all[3].index, 9u);
  EXPECT_DOUBLE_EQ(all[3].prominence, 4);
  EXPECT_DOUBLE_EQ(all[3].time_s, 0.09);

  const auto prominent = find_peaks(times(y.size()), y, {0, 2, 0});
  ASSERT_EQ(prominent.size(), 3u);  // the 3 drops out
  const auto high = find_peaks(times(y.size()), y, {4.5, 0, 0});
  ASSERT_EQ(high.size(), 2u);  // 5 and 8
  // Separation 0.04 s: the 8 (at 0.06) is chosen first, then 5 (0.05 away) and 4 (0.03 away:
  // dropped), 3 (0.03: dropped).
  const auto apart = find_peaks(times(y.size()), y, {0, 0, 0.04});
  ASSERT_EQ(apart.size(), 2u);
  EXPECT_EQ(apart[0].index, 1u);
  EXPECT_EQ(apart[1].index, 6u);
}

TEST(Peaks, EndsAndFlatSignalsHaveNoPeaks) {
  EXPECT_TRUE(find_peaks(times(4), {5, 1, 1, 6}, {}).empty());
  EXPECT_TRUE(find_peaks(times(4), {2, 2, 2, 2}, {}).empty());
  EXPECT_TRUE(find_peaks(times(4), {1, 2, 2, 2}, {}).empty());  // plateau reaching the end
}
