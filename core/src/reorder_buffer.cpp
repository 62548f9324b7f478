#include "radbias/reorder_buffer.h"

#include <tuple>

namespace radbias {

bool ReorderBuffer::LaterFirst::operator()(const BufferedPlot& a, const BufferedPlot& b) const {
  // priority_queue keeps the greatest on top; the greatest here is the earliest.
  return std::tie(a.plot.time_s, a.plot.radar_id, a.plot.target_id, a.arrival) >
         std::tie(b.plot.time_s, b.plot.radar_id, b.plot.target_id, b.arrival);
}

void ReorderBuffer::push(const Plot& plot, int radar_index) {
  heap_.push(BufferedPlot{plot, radar_index, arrivals_++});
}

std::vector<Plot> ReorderBuffer::plots() const {
  std::vector<Plot> plots;
  plots.reserve(heap_.size());
  for (auto queue = heap_; !queue.empty(); queue.pop()) plots.push_back(queue.top().plot);
  return plots;
}

}  // namespace radbias
