// Internal to radbias_io: what the CSV readers share (plots_csv.cpp,
// adsb_csv.cpp): the file read whole, the loop over its rows, rows split at
// commas, fields parsed completely or refused with a reason, the header
// compared column by column.
#pragma once

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>
#include <new>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "radbias/io/memory_advice.h"
#include "radbias/plot_admission.h"
#include "radbias/result.h"

namespace radbias::io::csv {

// Offending text is quoted in messages; a binary file must not flood them.
inline constexpr std::size_t kMaxQuotedChars = 40;

// From this size on a file's text sits in huge pages (FileText): half a
// huge page, where a single fault of one is cheaper than the 256 small ones
// it replaces.
inline constexpr std::size_t kLargeBytes = std::size_t{1} << 20;
// From this size on the rows read have their pages mapped ahead (read_rows).
inline constexpr std::size_t kPrefaultBytes = std::size_t{256} << 10;

inline std::string quoted(std::string_view text) {
  if (text.size() <= kMaxQuotedChars) return std::string(text);
  return std::string(text.substr(0, kMaxQuotedChars)) + "...";
}

inline std::string_view trim(std::string_view text) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t'; };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

// A field that failed to parse or validate; the caller adds "PATH:LINE: ".
struct FieldError {
  std::string reason;
};

// Parses the whole of `text` as a finite double. std::from_chars is used
// because it is locale-independent and reads back exactly what to_chars wrote.
inline bool parse_finite(std::string_view column, std::string_view text, double* value,
                         FieldError* error) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  if (ec == std::errc::result_out_of_range && ptr == end) {
    error->reason = std::string(column) + " is out of range (" + quoted(text) + ")";
    return false;
  }
  if (ec != std::errc() || ptr != end) {
    error->reason = std::string(column) + " is not a number (" + quoted(text) + ")";
    return false;
  }
  if (!std::isfinite(*value)) {
    error->reason = std::string(column) + " is not a finite number (" + quoted(text) + ")";
    return false;
  }
  return true;
}

// A time in seconds: finite, and within kMaxAbsTimeS (1e12 s) of its epoch,
// as the online estimator's check_plot takes it (plot_admission.h).
inline bool parse_time(std::string_view column, std::string_view text, double* value,
                       FieldError* error) {
  if (!parse_finite(column, text, value, error)) return false;
  if (!(std::abs(*value) <= kMaxAbsTimeS)) {
    error->reason = std::string(column) + " is beyond 1e12 s of its epoch (" + quoted(text) + ")";
    return false;
  }
  return true;
}

// An empty field is NaN ("none"); anything else must be a finite number.
inline bool parse_optional(std::string_view column, std::string_view text, double* value,
                           FieldError* error) {
  if (text.empty()) {
    *value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  return parse_finite(column, text, value, error);
}

// Parses the whole of `text` as an integer in [min_value, max_value].
inline bool parse_integer(std::string_view column, std::string_view text, std::int64_t min_value,
                          std::int64_t max_value, std::int64_t* value, FieldError* error) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  const bool out_of_range = (ec == std::errc::result_out_of_range && ptr == end) ||
                            (ec == std::errc() && (*value < min_value || *value > max_value));
  if (out_of_range) {
    error->reason = std::string(column) + " must be an integer in " + std::to_string(min_value) +
                    ".." + std::to_string(max_value) + " (" + quoted(text) + ")";
    return false;
  }
  if (ec != std::errc() || ptr != end) {
    error->reason = std::string(column) + " is not an integer (" + quoted(text) + ")";
    return false;
  }
  return true;
}

// Splits a row at commas (quoting is not part of the formats) into its
// first N fields, trimmed; returns the number of fields in the row. Fixed
// storage: this runs once per row of recordings of millions.
template <std::size_t N>
std::size_t split_fields(std::string_view line, std::array<std::string_view, N>* fields) {
  std::size_t count = 0;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string_view field =
        comma == std::string_view::npos ? line.substr(start) : line.substr(start, comma - start);
    if (count < N) (*fields)[count] = trim(field);
    ++count;
    if (comma == std::string_view::npos) return count;
    start = comma + 1;
  }
}

// Whether `line` is `header`, or `header` followed by more columns.
inline bool starts_with_header(std::string_view line, std::string_view header) {
  if (line.substr(0, header.size()) != header) return false;
  return line.size() == header.size() || line[header.size()] == ',';
}

// Which column of a header that is not `header` differs first, for the
// message: "column 2 is 'radar', expected 'radar_id'".
inline std::string first_difference(std::string_view line, std::string_view header) {
  std::string_view expected = header;
  for (int column = 1;; ++column) {
    const std::size_t e = expected.find(',');
    const std::size_t g = line.find(',');
    const std::string_view want = expected.substr(0, e);
    const std::string_view got = trim(line.substr(0, g));
    if (got != want) {
      // Appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on
      // "'" + std::string temporaries here.
      std::string message = "column " + std::to_string(column) + " is ";
      if (got.empty()) {
        message += "missing";
      } else {
        message += '\'';
        message += quoted(got);
        message += '\'';
      }
      message += ", expected '";
      message += want;
      message += '\'';
      return message;
    }
    if (e == std::string_view::npos) return "the header differs";
    expected.remove_prefix(e + 1);
    line = g == std::string_view::npos ? std::string_view() : line.substr(g + 1);
  }
}

// The rows of a CSV text whose first line is `header` (more columns may
// follow it; a UTF-8 byte order mark, as spreadsheet exports write, is
// skipped), one Row per non-empty line, time_s not decreasing. Lines may end
// in \r\n. on_header(line) sees the header line; parse_row(line, &row,
// &time_text, &error) reads one row, time_text its time_s field as written.
// Fails with "PATH:LINE: reason", or "PATH: empty file, ..." without a header.
template <typename Row, typename OnHeader, typename ParseRow>
Result<std::vector<Row>> read_rows(std::string_view contents, const std::string& path,
                                   std::string_view header, OnHeader&& on_header,
                                   ParseRow&& parse_row) {
  using R = Result<std::vector<Row>>;
  std::vector<Row> rows;
  // One row per line at most (after the header).
  rows.reserve(static_cast<std::size_t>(std::count(contents.begin(), contents.end(), '\n')) + 1);
  // Nearly every line is a row: the pages of a large recording's rows mapped
  // in one call (io::prefault_pages) rather than a fault each.
  if (rows.capacity() * sizeof(Row) >= kPrefaultBytes) {
    prefault_pages(rows.data(), rows.capacity() * sizeof(Row));
  }
  std::string_view rest = contents;
  std::size_t line_number = 0;
  bool have_header = false;
  double previous_time_s = 0.0;
  std::string_view previous_time_text;
  while (!rest.empty()) {
    const std::size_t newline = rest.find('\n');
    std::string_view line = rest.substr(0, newline);
    rest.remove_prefix(newline == std::string_view::npos ? rest.size() : newline + 1);
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    // Built only for a message: a string per row would cost more than its parse.
    const auto where = [&] { return path + ":" + std::to_string(line_number) + ": "; };

    if (!have_header) {
      if (line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
      if (!starts_with_header(line, header)) {
        return R::failure(where() + "expected the header '" + std::string(header) +
                          "': " + first_difference(line, header));
      }
      have_header = true;
      on_header(line);
      continue;
    }
    if (line.empty()) continue;

    Row row;
    std::string_view time_text;
    FieldError error;
    if (!parse_row(line, &row, &time_text, &error)) return R::failure(where() + error.reason);
    if (!rows.empty() && row.time_s < previous_time_s) {
      return R::failure(where() + "time_s decreases (" + quoted(time_text) + " after " +
                        quoted(previous_time_text) + ")");
    }
    previous_time_s = row.time_s;
    previous_time_text = time_text;
    rows.push_back(row);
  }
  if (!have_header) {
    return R::failure(path + ": empty file, expected the header '" + std::string(header) + "'");
  }
  return rows;
}

// A file's text. A large one (kLargeBytes and more) sits in whole
// 2 MiB pages advised huge (io::advise_huge_pages): one page fault per
// 2 MiB instead of one per 4 KiB, which on virtual machines costs several
// microseconds each (2.6 ms of CPU for the 1.6 MB of the yardstick's plots,
// docs/performance.md); a small one in a string.
class FileText {
 public:
  static constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

  std::string_view view() const {
    return pages_ ? std::string_view(pages_.get(), size_) : std::string_view(text_);
  }
  // Room for `bytes` characters, uninitialised; size() then says how many
  // were written.
  char* allocate(std::size_t bytes) {
    if (bytes < kLargeBytes) {
      text_.resize(bytes);
      return text_.data();
    }
    const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    pages_.reset(static_cast<char*>(std::aligned_alloc(kHugePageBytes, rounded)));
    if (!pages_) throw std::bad_alloc();
    advise_huge_pages(pages_.get(), rounded);
    return pages_.get();
  }
  void set_size(std::size_t bytes) {
    if (pages_) {
      size_ = bytes;
    } else {
      text_.resize(bytes);
    }
  }
  // Appends what a stream without a size gave (or what was appended to the
  // file since its size was taken): rare, so copied into a string.
  void append(std::string_view more) {
    if (pages_) {
      text_.assign(pages_.get(), size_);
      pages_.reset();
    }
    text_ += more;
  }

 private:
  struct Free {
    void operator()(char* p) const { std::free(p); }
  };
  std::unique_ptr<char, Free> pages_;
  std::size_t size_ = 0;
  std::string text_;
};

// The whole file, read at the size it has (no doubling of a string stream);
// a stream without a size (a pipe), or what was appended since, is read on.
// Fails with "PATH: cannot open file" or "PATH: cannot read file".
inline Result<FileText> read_whole_file(const std::string& path) {
  using R = Result<FileText>;
  std::ifstream file(path, std::ios::binary);
  if (!file) return R::failure(path + ": cannot open file");
  FileText contents;
  file.seekg(0, std::ios::end);
  const std::streamoff size = file.tellg();
  file.seekg(0, std::ios::beg);
  if (size > 0 && file) {
    file.read(contents.allocate(static_cast<std::size_t>(size)), size);
    contents.set_size(static_cast<std::size_t>(file.gcount()));
  }
  file.clear(file.rdstate() & std::ios::badbit);
  if (!file.bad() && file.peek() != std::char_traits<char>::eof()) {
    std::ostringstream rest;
    rest << file.rdbuf();
    contents.append(rest.view());
  }
  if (file.bad()) return R::failure(path + ": cannot read file");
  return contents;
}

}  // namespace radbias::io::csv
