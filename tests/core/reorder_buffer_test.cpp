#include "radbias/reorder_buffer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace radbias {
namespace {

Plot plot_at(double time_s, std::uint16_t radar_id, std::uint32_t target_id, double range_m) {
  Plot plot;
  plot.time_s = time_s;
  plot.radar_id = radar_id;
  plot.target_id = target_id;
  plot.measurement.range_m = range_m;
  return plot;
}

std::vector<Plot> release_all(ReorderBuffer& buffer, double until_s) {
  std::vector<Plot> out;
  buffer.release(until_s, [&out](const BufferedPlot& b) { out.push_back(b.plot); });
  return out;
}

TEST(ReorderBuffer, ReleasesInTimeThenRadarThenTargetThenArrivalOrder) {
  ReorderBuffer buffer;
  buffer.push(plot_at(2.0, 1, 7, 1.0), 0);
  buffer.push(plot_at(1.0, 2, 7, 2.0), 1);
  buffer.push(plot_at(1.0, 1, 9, 3.0), 0);
  buffer.push(plot_at(1.0, 1, 7, 4.0), 0);
  buffer.push(plot_at(1.0, 1, 7, 5.0), 0);  // same key: after the earlier arrival
  const std::vector<Plot> out = release_all(buffer, 10.0);
  ASSERT_EQ(out.size(), 5u);
  const std::vector<double> ranges = {4.0, 5.0, 3.0, 2.0, 1.0};
  for (std::size_t k = 0; k < out.size(); ++k) EXPECT_EQ(out[k].measurement.range_m, ranges[k]);
}

TEST(ReorderBuffer, HoldsWhatIsNewerAndCallsOlderPlotsLate) {
  ReorderBuffer buffer;
  EXPECT_FALSE(buffer.is_late(-1e9));  // nothing released yet
  buffer.push(plot_at(3.0, 1, 1, 0.0), 0);
  buffer.push(plot_at(5.0, 1, 1, 0.0), 0);
  EXPECT_EQ(release_all(buffer, 4.0).size(), 1u);
  EXPECT_TRUE(buffer.released_any());
  EXPECT_EQ(buffer.released_s(), 3.0);
  EXPECT_TRUE(buffer.is_late(2.9));
  EXPECT_FALSE(buffer.is_late(3.0));  // as old as the newest released: still in order
  ASSERT_EQ(buffer.plots().size(), 1u);
  EXPECT_EQ(buffer.plots()[0].time_s, 5.0);
}

TEST(ReorderBuffer, ARestoredBufferReleasesAsTheOriginal) {
  ReorderBuffer original;
  original.push(plot_at(1.0, 1, 1, 0.0), 0);
  release_all(original, 1.0);
  for (int k = 0; k < 4; ++k) original.push(plot_at(2.0 + (k % 2), 2, 3, k), 1);
  ReorderBuffer restored;
  restored.restore(original.released_any(), original.released_s(), original.plots(),
                   [](const Plot& p) { return p.radar_id - 1; });
  EXPECT_EQ(restored.released_s(), 1.0);
  EXPECT_TRUE(restored.is_late(0.5));
  std::vector<int> indices;
  std::vector<Plot> out;
  restored.release(10.0, [&](const BufferedPlot& b) {
    out.push_back(b.plot);
    indices.push_back(b.radar_index);
  });
  const std::vector<Plot> expected = release_all(original, 10.0);
  ASSERT_EQ(out.size(), expected.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    EXPECT_EQ(out[k].measurement.range_m, expected[k].measurement.range_m);
    EXPECT_EQ(indices[k], 1);
  }
}

}  // namespace
}  // namespace radbias
