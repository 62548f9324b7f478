// The settings of radbias-gateway and its configuration file, gateway.yaml
// (deploy/radbias-gateway.yaml, tools/gateway/README.md): the same settings
// as its options, read into them before the command line, which wins.
#pragma once

#include <string>
#include <vector>

#include "radbias/idl/bus.h"
#include "radbias/result.h"

namespace radbias::tools {

// wait_readers' default: 1 with a capture (a replay that starts before the
// service would be lost), 0 live (the feed does not wait).
inline constexpr int kWaitReadersAuto = -1;

struct GatewayArgs {
  std::vector<std::string> udp;  // GROUP:PORT[@IFACE][/from=SOURCE]
  // --udp: a datagram equal to one received this long before is a redundant
  // copy (tools/gateway/redundant_copies.h).
  double copy_window_s = 2.0;
  // The edition of the CAT021 records, which they do not say
  // (radbias/asterix/decoder.h): "2.1" ... "2.6" or "0.23".
  std::string cat021_edition = "2.6";
  std::string pcap_path;
  std::string rate_text = "1";
  std::string sites_path;
  std::string config_path;
  bus::BusOptions bus;
  int batch = 0;  // plots per radbias/plot_batches sample, 0: radbias/plots
  double batch_span_s = 0.5;
  int wait_readers = kWaitReadersAuto;
  double wait_timeout_s = 10.0;
  double linger_s = 1.0;
  double stats_interval_s = 5.0;
  // A sites-file position further than this from the radar's own I034/120
  // is warned of (radbias/asterix/radar_sites.h).
  double site_mismatch_m = 50.0;
  // CAT063 out (tools/gateway/README.md, "CAT063 out"): destinations
  // ADDRESS:PORT[@IFACE]; radbias's own SAC and SIC (I063/010), -1 unset,
  // required with a destination; the service identification (I063/015).
  std::vector<std::string> cat063_out;
  int cat063_sac = -1;
  int cat063_sic = -1;
  int cat063_service_id = 1;
  bool cat063_exclusive = false;  // read a hot-standby pair's exclusive topics
  // A radar's last record sent again after this long without one (0: never).
  double cat063_refresh_s = 10.0;
};

// Reads the file at `path` into *args: the keys it has replace their
// values. Relative paths in it are relative to the file's directory. An
// unknown key, a key given twice, a value of the wrong kind or out of its
// range fails with "PATH:LINE: reason", leaving *args partly read.
Result<bool> read_gateway_config(const std::string& path, GatewayArgs* args);

}  // namespace radbias::tools
