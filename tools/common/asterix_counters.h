// The asterix library's counters as the tools print them (radbias decode,
// radbias-gateway): what was skipped, by reason, one line per stage; and
// what became of the CAT021 reports.
#pragma once

#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "radbias/asterix/adsb_reports.h"
#include "radbias/asterix/capture.h"
#include "radbias/asterix/decoder.h"
#include "radbias/asterix/plots.h"

namespace radbias::tools {

// The check of --cat021-edition (radbias decode and estimate,
// radbias-gateway, and the gateway's cat021_edition): empty when `text`
// names an edition the decoder reads, else why not.
inline std::string cat021_edition_error(const std::string& text) {
  if (asterix::parse_cat021_edition(text)) return "";
  return std::string("the CAT021 edition must be ") + asterix::kCat021Editions + " (got '" + text +
         "')";
}

// "a 3, b 1" of the non-zero counters, or "none".
inline std::string nonzero(const std::vector<std::pair<const char*, std::uint64_t>>& counters) {
  std::ostringstream text;
  for (const auto& [name, value] : counters) {
    if (value == 0) continue;
    if (text.tellp() > 0) text << ", ";
    text << name << " " << value;
  }
  return text.tellp() > 0 ? text.str() : "none";
}

// "  skipped packets: ...\n" (when capture is given), "  skipped blocks: ...",
// "  skipped records: ...", "  reports not plots: ..." and, when there were
// any, "  times of day >= 24 h dropped: N".
inline std::string skipped_lines(const asterix::CaptureCounters* capture,
                                 const asterix::DecodeCounters& d, const asterix::PlotCounters& p) {
  std::ostringstream text;
  if (capture != nullptr) {
    const asterix::CaptureCounters& c = *capture;
    text << "  skipped packets: "
         << nonzero({{"not IPv4", c.not_ipv4},
                     {"not UDP", c.not_udp},
                     {"IP fragments", c.ip_fragments},
                     {"truncated frames", c.truncated_frames}})
         << "\n";
  }
  text << "  skipped blocks: "
       << nonzero({{"truncated block", d.truncated_block},
                   {"LEN < 3", d.bad_block_length},
                   {"unknown category", d.unknown_category},
                   {"empty", d.empty_blocks}})
       << "\n  skipped records: "
       << nonzero({{"FSPEC past the block", d.fspec_overrun},
                   {"empty FSPEC", d.empty_fspec},
                   {"item beyond the UAP", d.item_beyond_uap},
                   {"truncated record", d.truncated_record},
                   {"undefined subfield", d.undefined_subfield},
                   {"explicit length 0", d.bad_explicit_length},
                   {"CAT021 of the other edition (--cat021-edition)", d.cat021_other_edition}})
       << "\n  reports not plots: "
       << nonzero({{"without position (I048/040)", p.without_position},
                   {"without source (I048/010)", p.without_source},
                   {"without time (I048/140)", p.without_time}})
       << "\n";
  if (d.bad_time_of_day > 0)
    text << "  times of day >= 24 h dropped: " << d.bad_time_of_day << "\n";
  return text.str();
}

// "  ADS-B reports: N (without geometric height H, without NACp P); duplicates
// dropped D\n" (D only when given: the gateway drops none) and
// "  CAT021 records not ADS-B reports: ...\n".
inline std::string adsb_lines(const asterix::AdsbCounters& a,
                              std::optional<std::uint64_t> duplicates = std::nullopt) {
  std::ostringstream text;
  text << "  ADS-B reports: " << a.adsb_reports << " (without geometric height "
       << a.without_geometric_height << ", without NACp " << a.without_nacp << ")";
  if (duplicates) text << "; duplicates dropped " << *duplicates;
  text << "\n  CAT021 records not ADS-B reports: "
       << nonzero({{"without position (I021/130, 131)", a.without_position},
                   {"without source (I021/010)", a.without_source},
                   {"without time (I021/071, 073)", a.without_time},
                   {"without address (I021/080)", a.without_address},
                   {"not an ICAO address (I021/040 ATP)", a.not_icao_address},
                   {"position out of range", a.bad_position}})
       << "\n";
  return text.str();
}

}  // namespace radbias::tools
