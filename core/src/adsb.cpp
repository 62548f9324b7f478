#include "radbias/adsb.h"

#include <array>
#include <limits>

namespace radbias {

double nacp_epu_m(int nacp) {
  // DO-260B, NACp: the estimated position uncertainty (95 %) below which the
  // category is announced; 1 NM = 1852 m.
  static constexpr std::array<double, 12> kEpu = {
      std::numeric_limits<double>::quiet_NaN(),  // 0: unknown
      18520.0,
      7408.0,
      3704.0,
      1852.0,
      926.0,
      555.6,
      185.2,
      92.6,
      30.0,
      10.0,
      3.0};
  if (nacp < 1 || nacp > 11) return std::numeric_limits<double>::quiet_NaN();
  return kEpu[static_cast<std::size_t>(nacp)];
}

}  // namespace radbias
