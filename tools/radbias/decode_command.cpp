// radbias decode: ASTERIX (pcap, pcapng or a raw stream) -> the plots CSV,
// with what was read, decoded and skipped on stderr.
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "commands.h"
#include "radbias/asterix/capture.h"
#include "radbias/io/plots_csv.h"

namespace radbias::tools {
namespace {

struct DecodeArgs {
  std::string input_path;
  std::string out_path;
  std::optional<double> reference_utc_s;
  bool keep_duplicates = false;
};

// "a 3, b 1" of the non-zero counters, or "none".
std::string nonzero(const std::vector<std::pair<const char*, std::uint64_t>>& counters) {
  std::ostringstream text;
  for (const auto& [name, value] : counters) {
    if (value == 0) continue;
    if (text.tellp() > 0) text << ", ";
    text << name << " " << value;
  }
  return text.tellp() > 0 ? text.str() : "none";
}

void print_summary(const std::string& path, const asterix::AsterixPlots& r) {
  const auto& c = r.capture;
  const auto& d = r.decode;
  const auto& p = r.plot;
  std::cerr << path << ": " << to_string(r.format);
  if (r.format != asterix::InputFormat::kRawAsterix) {
    std::cerr << ", " << c.packets << " packets, " << c.datagrams << " UDP datagrams";
  }
  std::cerr << "\n  decoded: " << d.blocks << " data blocks, " << d.cat048_records
            << " CAT048 records, " << d.cat034_records << " CAT034 records\n"
            << "  plots: " << p.plots << " (without Mode S address " << p.without_mode_s
            << ", without valid Mode C " << p.without_mode_c << "); duplicates dropped "
            << r.duplicate_plots << "\n";
  if (r.format != asterix::InputFormat::kRawAsterix) {
    std::cerr << "  skipped packets: "
              << nonzero({{"not IPv4", c.not_ipv4},
                          {"not UDP", c.not_udp},
                          {"IP fragments", c.ip_fragments},
                          {"truncated frames", c.truncated_frames}})
              << "\n";
  }
  std::cerr << "  skipped blocks: "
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
                        {"explicit length 0", d.bad_explicit_length}})
            << "\n  reports not plots: "
            << nonzero({{"without position (I048/040)", p.without_position},
                        {"without source (I048/010)", p.without_source},
                        {"without time (I048/140)", p.without_time}})
            << "\n";
  if (d.bad_time_of_day > 0) {
    std::cerr << "  times of day >= 24 h dropped: " << d.bad_time_of_day << "\n";
  }
  if (!r.capture_damage.empty()) {
    std::cerr << "  capture damaged, read stopped there: " << r.capture_damage << "\n";
  }
}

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
  return 0;
}

}  // namespace

Command add_decode_command(CLI::App& app) {
  auto args = std::make_shared<DecodeArgs>();
  CLI::App* sub = app.add_subcommand(
      "decode", "ASTERIX CAT048 (pcap, pcapng or raw stream) to the plots CSV; counts on stderr");
  sub->add_option("FILE", args->input_path, "pcap, pcapng or raw ASTERIX file")->required();
  sub->add_option("--out", args->out_path, "plots CSV to write")->required();
  sub->add_option("--reference-utc-s", args->reference_utc_s,
                  "UTC time (s since 1970) near the recording, whose day dates the times of "
                  "day (default: each packet's time; for a raw stream, the file's mtime)");
  sub->add_flag("--keep-duplicates", args->keep_duplicates,
                "keep plots repeated exactly (the same datagram over redundant networks)");
  return [args] { return run_decode(*args); };
}

}  // namespace radbias::tools
