// Wireshark's reading of a capture, for the tests that hold the project's
// ASTERIX against its dissector: a capture of one record a datagram for
// tshark to read, tshark's `-T fields` output as rows, and a row's fields by
// name held against ours. The tests run tshark themselves (Debian package
// tshark, deploy/install-deps.sh).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "command_runner.h"
#include "radbias/asterix/encoder.h"
#include "radbias/asterix/pcap_writer.h"

namespace radbias::testing {

// Writes `records` of `category` to a pcap, one record a datagram, record k
// stamped t0_s + k * step_s (UTC seconds). Port 8600 is ASTERIX's: tshark
// decodes it without being told.
inline void write_records_pcap(const std::string& pcap, std::uint8_t category,
                               const std::vector<std::vector<std::uint8_t>>& records, double t0_s,
                               double step_s) {
  auto writer = asterix::PcapWriter::open(pcap);
  ASSERT_TRUE(writer.ok()) << writer.error();
  for (std::size_t k = 0; k < records.size(); ++k) {
    std::vector<std::uint8_t> payload;
    asterix::append_data_blocks(category, std::span(&records[k], 1), payload);
    ASSERT_TRUE((*writer)->write_datagram(payload, t0_s + static_cast<double>(k) * step_s).ok());
  }
  ASSERT_TRUE((*writer)->close().ok());
}

inline std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t tab = line.find('\t', start);
    out.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) return out;
    start = tab + 1;
  }
}

// `tshark OPTIONS -r PCAP -T fields -e asterix.F ...` for the fields F: one
// row a packet, its fields in their order (empty where the packet has none).
// No rows, and a test failure, when tshark does not run.
inline std::vector<std::vector<std::string>> tshark_fields(const std::string& pcap,
                                                           const std::vector<std::string>& fields,
                                                           const std::string& options = "") {
  std::string command = "tshark " + options + " -r " + pcap + " -T fields -E separator=/t";
  for (const std::string& field : fields) command += " -e asterix." + field;
  const CommandResult run = run_command(command, Stderr::kDiscarded);
  EXPECT_EQ(run.status, 0) << "tshark did not run (Debian package tshark, deploy/install-deps.sh)";
  std::vector<std::vector<std::string>> rows;
  if (run.status != 0) return rows;
  std::istringstream lines(run.out);
  for (std::string line; std::getline(lines, line);) rows.push_back(split_tabs(line));
  return rows;
}

// One packet's fields, by name, held against ours: present in both or
// neither, and equal; numbers within tshark's printed precision (15
// significant digits), integers exactly (tshark may print them in hex).
class TsharkRow {
 public:
  TsharkRow(const std::vector<std::string>& names, std::vector<std::string> values)
      : names_(names), values_(std::move(values)) {
    EXPECT_EQ(values_.size(), names_.size());
  }

  // The field's text; empty where the packet has none.
  std::optional<std::string> column(const std::string& name) const {
    const auto at = std::find(names_.begin(), names_.end(), name);
    if (at == names_.end()) {
      ADD_FAILURE() << "no field " << name;
      return std::nullopt;
    }
    const auto i = static_cast<std::size_t>(at - names_.begin());
    if (i >= values_.size() || values_[i].empty()) return std::nullopt;
    return values_[i];
  }

  void number(const std::string& name, std::optional<double> ours) {
    const std::optional<std::string> theirs = column(name);
    ASSERT_EQ(ours.has_value(), theirs.has_value()) << name << " '" << theirs.value_or("") << "'";
    if (!ours) return;
    const double value = std::stod(*theirs);
    const double difference = std::abs(*ours - value) / std::max(1.0, std::abs(value));
    largest_difference_ = std::max(largest_difference_, difference);
    EXPECT_LE(difference, 1e-12) << name << " " << *theirs;
    ++compared_;
  }

  void integer(const std::string& name, std::optional<long> ours) {
    const std::optional<std::string> theirs = column(name);
    ASSERT_EQ(ours.has_value(), theirs.has_value()) << name << " '" << theirs.value_or("") << "'";
    if (!ours) return;
    EXPECT_EQ(*ours, std::stol(*theirs, nullptr, 0)) << name;
    ++compared_;
  }

  int compared() const { return compared_; }
  // Of the numbers, relative to max(1, |tshark's|).
  double largest_difference() const { return largest_difference_; }

 private:
  const std::vector<std::string>& names_;
  std::vector<std::string> values_;
  int compared_ = 0;
  double largest_difference_ = 0.0;
};

}  // namespace radbias::testing
