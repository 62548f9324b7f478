// radbias decode: ASTERIX (pcap, pcapng or a raw stream) -> the plots CSV
// (CAT048), the ADS-B CSV (CAT021), the radars' sites of I034/120 (CAT034)
// and a tracker's sensor status messages as JSON lines (CAT063), with what
// was read, decoded and skipped on stderr.
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../common/asterix_counters.h"
#include "commands.h"
#include "radbias/asterix/capture.h"
#include "radbias/asterix/radar_sites.h"
#include "radbias/asterix/sensor_status.h"
#include "radbias/io/adsb_csv.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/sites_yaml.h"
#include "radbias/io/text_file.h"

namespace radbias::tools {
namespace {

struct DecodeArgs {
  std::string input_path;
  std::string out_path;
  std::string adsb_out_path;
  std::string sites_out_path;
  std::string cat063_out_path;
  std::optional<double> reference_utc_s;
  bool keep_duplicates = false;
  bool detection = false;  // the plots CSV's detection column (I048/020 TYP)
  std::string cat021_edition = "2.6";
};

void print_summary(const std::string& path, const asterix::AsterixPlots& r,
                   asterix::Cat021Edition edition) {
  const auto& c = r.capture;
  const auto& d = r.decode;
  const auto& p = r.plot;
  std::cerr << path << ": " << to_string(r.format);
  if (r.format != asterix::InputFormat::kRawAsterix) {
    std::cerr << ", " << c.packets << " packets, " << c.datagrams << " UDP datagrams";
  }
  std::cerr << "\n  decoded: " << d.blocks << " data blocks, " << d.cat048_records
            << " CAT048 records, " << d.cat034_records << " CAT034 records, " << d.cat021_records
            << " CAT021 records (edition " << to_string(edition) << "), " << d.cat063_records
            << " CAT063 records\n"
            << "  plots: " << p.plots << " (without Mode S address " << p.without_mode_s
            << ", without valid Mode C " << p.without_mode_c << "); duplicates dropped "
            << r.duplicate_plots << "\n";
  if (d.cat021_records > 0) std::cerr << adsb_lines(r.adsb, r.duplicate_adsb_reports);
  std::cerr << skipped_lines(r.format != asterix::InputFormat::kRawAsterix ? &c : nullptr, d, p);
}

const char* connection_name(std::uint8_t connection) {
  switch (connection & 3) {
    case 0:
      return "operational";
    case 1:
      return "degraded";
    case 2:
      return "initialization";
    default:
      return "not connected";
  }
}

// One CAT063 record as a JSON object: its items in the standard's units
// under their names, then the biases in radbias's SI names (those of the
// estimate JSON). An item the record did not carry is absent.
nlohmann::json cat063_json(const asterix::Cat063Message& m) {
  nlohmann::json j = nlohmann::json::object();
  if (std::isfinite(m.time_utc_s)) j["time_utc_s"] = m.time_utc_s;
  if (m.source) {
    j["sac"] = m.source->sac;
    j["sic"] = m.source->sic;
  }
  if (m.service_id) j["service_id"] = *m.service_id;
  if (m.time_of_day_s) j["time_of_day_s"] = *m.time_of_day_s;
  if (m.sensor) {
    j["radar_id"] = m.sensor->radar_id();
    j["sensor_sac"] = m.sensor->sac;
    j["sensor_sic"] = m.sensor->sic;
  }
  if (m.status) {
    j["con"] = m.status->connection;
    j["status"] = connection_name(m.status->connection);
  }
  if (m.time_stamping_bias_ms) j["time_stamping_bias_ms"] = *m.time_stamping_bias_ms;
  if (m.ssr_range) {
    j["ssr_range_gain"] = m.ssr_range->gain;
    j["ssr_range_bias_nm"] = m.ssr_range->bias_nm;
  }
  if (m.ssr_azimuth_bias_deg) j["ssr_azimuth_bias_deg"] = *m.ssr_azimuth_bias_deg;
  if (m.psr_range) {
    j["psr_range_gain"] = m.psr_range->gain;
    j["psr_range_bias_nm"] = m.psr_range->bias_nm;
  }
  if (m.psr_azimuth_bias_deg) j["psr_azimuth_bias_deg"] = *m.psr_azimuth_bias_deg;
  if (m.psr_elevation_bias_deg) j["psr_elevation_bias_deg"] = *m.psr_elevation_bias_deg;
  if (const auto b = asterix::sensor_biases_from_message(m)) {
    if (m.ssr_range || m.psr_range) {
      j["range_offset_m"] = b->bias.range_offset_m;
      j["range_gain"] = b->bias.range_gain;
    }
    if (m.ssr_azimuth_bias_deg || m.psr_azimuth_bias_deg) {
      j["azimuth_offset_rad"] = b->bias.azimuth_offset_rad;
    }
    if (b->elevation_estimated) j["elevation_offset_rad"] = b->bias.elevation_offset_rad;
    if (b->time_offset_estimated) j["time_offset_s"] = b->bias.time_offset_s;
  }
  return j;
}

Result<bool> write_cat063_json_lines(const std::string& path,
                                     const std::vector<asterix::Cat063Message>& messages) {
  std::string text;
  for (const asterix::Cat063Message& m : messages) text += cat063_json(m).dump() + "\n";
  return io::write_text_file(path, text);
}

// The sites of the radars that sent I034/120; a radar with plots that sent
// none is named (its site must come from elsewhere).
Result<bool> write_reported_sites(const std::string& path, const asterix::AsterixPlots& read) {
  const auto reported = asterix::reported_sites(read.service_messages);
  std::vector<Radar> radars;
  radars.reserve(reported.size());
  for (const auto& [id, site] : reported) radars.push_back(asterix::radar_from_reported_site(site));
  std::set<std::uint16_t> without;
  for (const Plot& plot : read.plots) {
    if (!reported.contains(plot.radar_id)) without.insert(plot.radar_id);
  }
  if (radars.empty()) {
    return Result<bool>::failure(path + ": not written: no radar sent its position (I034/120)");
  }
  if (auto written = io::write_sites_yaml(path, radars); !written) return written;
  std::cerr << "wrote " << radars.size() << " radar sites from I034/120 to " << path
            << " (default sigmas: range " << asterix::kDefaultSigmaRangeM << " m, azimuth "
            << asterix::kDefaultSigmaAzimuthRad << " rad, 2D; interfaces.md section 2)\n";
  if (!without.empty()) {
    std::cerr << "radbias decode: warning: radars with plots that sent no I034/120, not in " << path
              << ":";
    for (std::uint16_t id : without) {
      std::cerr << " " << id << " (SAC " << (id >> 8) << " SIC " << (id & 0xFF) << ")";
    }
    std::cerr << "\n";
  }
  return true;
}

// The exit status of a capture damaged part way (interfaces.md section 3).
constexpr int kDamagedCapture = 3;

int run_decode(const DecodeArgs& args) {
  auto fail = [](const std::string& message) {
    std::cerr << "radbias decode: " << message << "\n";
    return 1;
  };
  asterix::AsterixReadOptions options;
  options.reference_utc_s = args.reference_utc_s;
  options.keep_duplicates = args.keep_duplicates;
  options.decode.cat021_edition = *asterix::parse_cat021_edition(args.cat021_edition);
  const auto read = asterix::read_asterix_plots(args.input_path, options);
  if (!read) return fail(args.input_path + ": " + read.error());
  print_summary(args.input_path, *read, options.decode.cat021_edition);
  std::vector<Plot> plots = read->plots;
  // Without --detection the CSV has the columns it always had.
  if (!args.detection) {
    for (Plot& plot : plots) plot.detection = Detection::kUnknown;
  }
  const auto written = io::write_plots_csv(args.out_path, plots);
  if (!written) return fail(written.error());
  std::cerr << "wrote " << read->plots.size() << " plots to " << args.out_path << "\n";
  if (!args.adsb_out_path.empty()) {
    const auto adsb_written = io::write_adsb_csv(args.adsb_out_path, read->adsb_reports);
    if (!adsb_written) return fail(adsb_written.error());
    std::cerr << "wrote " << read->adsb_reports.size() << " ADS-B reports to " << args.adsb_out_path
              << "\n";
  } else if (!read->adsb_reports.empty()) {
    std::cerr << read->adsb_reports.size()
              << " ADS-B reports (CAT021) not written: --adsb-out FILE writes them\n";
  }
  if (!args.sites_out_path.empty()) {
    if (auto written = write_reported_sites(args.sites_out_path, *read); !written) {
      return fail(written.error());
    }
  }
  if (!args.cat063_out_path.empty()) {
    const auto written = write_cat063_json_lines(args.cat063_out_path, read->sensor_status);
    if (!written) return fail(written.error());
    std::cerr << "wrote " << read->sensor_status.size() << " CAT063 records to "
              << args.cat063_out_path << "\n";
  } else if (!read->sensor_status.empty()) {
    std::cerr << read->sensor_status.size()
              << " CAT063 records not written: --cat063-out FILE writes them\n";
  }
  if (!read->capture_damage.empty()) {
    // What preceded the damage is written; the exit status says it is not all.
    std::cerr << "radbias decode: " << args.input_path << ": capture " << read->capture_damage
              << "; wrote what precedes it, exit " << kDamagedCapture << "\n";
    return kDamagedCapture;
  }
  return 0;
}

}  // namespace

Command add_decode_command(CLI::App& app) {
  auto args = std::make_shared<DecodeArgs>();
  CLI::App* sub = app.add_subcommand(
      "decode",
      "ASTERIX CAT048 (pcap, pcapng or raw stream) to the plots CSV, CAT021 to the ADS-B CSV, "
      "CAT034's I034/120 to a sites file, CAT063 to JSON lines; counts on stderr");
  sub->add_option("FILE", args->input_path, "pcap, pcapng or raw ASTERIX file")->required();
  sub->add_option("--out", args->out_path, "plots CSV to write")->required();
  sub->add_option("--adsb-out", args->adsb_out_path,
                  "ADS-B CSV to write the CAT021 reports to (interfaces.md section 4)");
  sub->add_option("--sites-out", args->sites_out_path,
                  "sites YAML to write the radars' positions of I034/120 to, with default sigmas "
                  "(interfaces.md section 2)");
  sub->add_option("--cat063-out", args->cat063_out_path,
                  "JSON lines to write the CAT063 sensor status messages to, one per record "
                  "(interfaces.md section 5)");
  sub->add_option("--reference-utc-s", args->reference_utc_s,
                  "UTC time (s since 1970) near the recording, whose day dates the times of "
                  "day (default: each packet's time; for a raw stream, the file's mtime)");
  sub->add_flag("--detection", args->detection,
                "write each plot's detection (I048/020 TYP: psr, ssr, combined) as the plots CSV's "
                "detection column, for sites with channels: separate (interfaces.md section 5)");
  sub->add_flag("--keep-duplicates", args->keep_duplicates,
                "keep plots and ADS-B reports repeated exactly (the same datagram over redundant "
                "networks)");
  sub->add_option("--cat021-edition", args->cat021_edition,
                  "the edition of the CAT021 records, which they do not say: 2.1 ... 2.6 (one "
                  "UAP) or 0.23 (asterix/README.md, Editions)")
      ->check(CLI::Validator(cat021_edition_error, "EDITION"))
      ->capture_default_str();
  return [args] { return run_decode(*args); };
}

}  // namespace radbias::tools
