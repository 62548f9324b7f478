// radbias decode: ASTERIX (pcap, pcapng or a raw stream) -> the plots CSV
// (CAT048) and the ADS-B CSV (CAT021), with what was read, decoded and
// skipped on stderr.
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../common/asterix_counters.h"
#include "commands.h"
#include "radbias/asterix/capture.h"
#include "radbias/io/adsb_csv.h"
#include "radbias/io/plots_csv.h"

namespace radbias::tools {
namespace {

struct DecodeArgs {
  std::string input_path;
  std::string out_path;
  std::string adsb_out_path;
  std::optional<double> reference_utc_s;
  bool keep_duplicates = false;
};

void print_summary(const std::string& path, const asterix::AsterixPlots& r) {
  const auto& c = r.capture;
  const auto& d = r.decode;
  const auto& p = r.plot;
  std::cerr << path << ": " << to_string(r.format);
  if (r.format != asterix::InputFormat::kRawAsterix) {
    std::cerr << ", " << c.packets << " packets, " << c.datagrams << " UDP datagrams";
  }
  std::cerr << "\n  decoded: " << d.blocks << " data blocks, " << d.cat048_records
            << " CAT048 records, " << d.cat034_records << " CAT034 records, " << d.cat021_records
            << " CAT021 records\n"
            << "  plots: " << p.plots << " (without Mode S address " << p.without_mode_s
            << ", without valid Mode C " << p.without_mode_c << "); duplicates dropped "
            << r.duplicate_plots << "\n";
  if (d.cat021_records > 0) std::cerr << adsb_lines(r.adsb, r.duplicate_adsb_reports);
  std::cerr << skipped_lines(r.format != asterix::InputFormat::kRawAsterix ? &c : nullptr, d, p);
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
  const auto read = asterix::read_asterix_plots(args.input_path, options);
  if (!read) return fail(args.input_path + ": " + read.error());
  print_summary(args.input_path, *read);
  const auto written = io::write_plots_csv(args.out_path, read->plots);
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
      "ASTERIX CAT048 (pcap, pcapng or raw stream) to the plots CSV, CAT021 to the ADS-B CSV; "
      "counts on stderr");
  sub->add_option("FILE", args->input_path, "pcap, pcapng or raw ASTERIX file")->required();
  sub->add_option("--out", args->out_path, "plots CSV to write")->required();
  sub->add_option("--adsb-out", args->adsb_out_path,
                  "ADS-B CSV to write the CAT021 reports to (interfaces.md section 4)");
  sub->add_option("--reference-utc-s", args->reference_utc_s,
                  "UTC time (s since 1970) near the recording, whose day dates the times of "
                  "day (default: each packet's time; for a raw stream, the file's mtime)");
  sub->add_flag("--keep-duplicates", args->keep_duplicates,
                "keep plots and ADS-B reports repeated exactly (the same datagram over redundant "
                "networks)");
  return [args] { return run_decode(*args); };
}

}  // namespace radbias::tools
