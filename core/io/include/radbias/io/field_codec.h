// The snapshot file's encoding of a field list (snapshot.h): a type says its
// fields once, in order, as `fields(visitor, value)` (core/internal/radbias/
// online_state.h for the estimator's, service/src/feed_state.h for the
// service's), and the same list drives the writer, the reader and the
// smallest size of an item that the reader checks a count against. Adding a
// field is one edit; the bytes follow from the list.
//
// Encoding, little-endian: an integer in its own width (bool: one byte, 0 or
// 1; an enum: one byte), a double as its 8 IEEE bytes, a string and every
// list as a uint32 count and its items, an optional as a bool and the value
// (its default when absent), a fixed-size Eigen matrix row by row, counts
// indexed by an enum as a list of (name, int64) so that a reason added or
// moved later shifts nothing. Fields added in a later format version are
// listed as `visitor.since(version, [&] { ...fields... })`: written and read
// only in bytes of that version or later (writer and reader are told the
// version of their bytes), so that an older file still reads.
#pragma once

#include <Eigen/Core>
#include <array>
#include <bit>
#include <concepts>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace radbias::io {

// The first problem found while decoding; decode_snapshot turns it into a
// Result, so it never leaves the io library.
struct BadSnapshot {
  std::string message;
};

namespace field_codec_detail {

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};
template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};
template <class T>
concept FixedMatrix = requires {
  T::RowsAtCompileTime;
  T::ColsAtCompileTime;
}
&&(T::RowsAtCompileTime > 0) && (T::ColsAtCompileTime > 0);

}  // namespace field_codec_detail

// Appends the fields of a value to a byte string.
class FieldWriter {
 public:
  // `version`: the format version to write; the fields added since a later
  // one are left out (what a build of that version wrote).
  explicit FieldWriter(std::string* out,
                       std::uint32_t version = std::numeric_limits<std::uint32_t>::max())
      : out_(out), version_(version) {}

  template <class T>
  void operator()(const char* /*name*/, const T& value) {
    using namespace field_codec_detail;
    if constexpr (std::is_same_v<T, bool>) {
      little(value ? 1 : 0, 1);
    } else if constexpr (std::is_enum_v<T>) {
      little(static_cast<std::uint64_t>(value), 1);
    } else if constexpr (std::is_same_v<T, double>) {
      little(std::bit_cast<std::uint64_t>(value), 8);
    } else if constexpr (std::is_integral_v<T>) {
      little(static_cast<std::uint64_t>(value), sizeof(T));
    } else if constexpr (std::is_same_v<T, std::string>) {
      count(value.size());
      out_->append(value);
    } else if constexpr (IsOptional<T>::value) {
      (*this)("", value.has_value());
      (*this)("", value.value_or(typename T::value_type{}));
    } else if constexpr (std::is_same_v<T, std::vector<bool>>) {
      count(value.size());
      for (const bool b : value) (*this)("", b);
    } else if constexpr (IsVector<T>::value) {
      count(value.size());
      for (const auto& item : value) (*this)("", item);
    } else if constexpr (FixedMatrix<T>) {
      for (int i = 0; i < value.rows(); ++i) {
        for (int j = 0; j < value.cols(); ++j) (*this)("", static_cast<double>(value(i, j)));
      }
    } else {
      fields(*this, value);
    }
  }
  // Ranges over [0, last]; written as the byte.
  template <class Enum>
  void enumerated(const char* name, const Enum& value, Enum /*last*/) {
    (*this)(name, value);
  }
  // Fields of format `version` and later.
  template <class Fields>
  void since(std::uint32_t version, Fields&& fields_of_version) {
    if (version_ >= version) fields_of_version();
  }
  // counts[i] under name_of(i).
  template <std::size_t N, class NameOf>
  void named_counts(const char* /*name*/, const std::array<std::int64_t, N>& counts,
                    NameOf&& name_of) {
    count(N);
    for (std::size_t i = 0; i < N; ++i) {
      (*this)("", name_of(static_cast<int>(i)));
      (*this)("", counts[i]);
    }
  }
  template <class Key, std::size_t N, class NameOf>
  void named_counts_by_key(const char* name,
                           const std::map<Key, std::array<std::int64_t, N>>& counts,
                           NameOf&& name_of) {
    count(counts.size());
    for (const auto& [key, by_name] : counts) {
      (*this)("", key);
      named_counts(name, by_name, name_of);
    }
  }

 private:
  void count(std::size_t n) { little(n, 4); }
  void little(std::uint64_t v, std::size_t bytes) {
    char buffer[8];
    for (std::size_t i = 0; i < bytes; ++i) buffer[i] = static_cast<char>((v >> (8 * i)) & 0xff);
    out_->append(buffer, bytes);
  }
  std::string* out_;
  std::uint32_t version_;
};

// The fewest bytes a value of a type can take (every list and string empty):
// what FieldReader checks a list's count against.
class FieldSize {
 public:
  template <class T>
  void operator()(const char* name, const T& value) {
    std::string bytes;
    FieldWriter writer(&bytes);
    writer(name, value);
    bytes_ += bytes.size();
  }
  template <class Enum>
  void enumerated(const char* /*name*/, const Enum& /*value*/, Enum /*last*/) {
    bytes_ += 1;
  }
  // Not counted: the fewest bytes are those of the oldest version read.
  template <class Fields>
  void since(std::uint32_t /*version*/, Fields&& /*fields_of_version*/) {}
  template <class Counts, class NameOf>
  void named_counts(const char* /*name*/, const Counts& /*counts*/, NameOf&& /*name_of*/) {
    bytes_ += 4;
  }
  template <class Counts, class NameOf>
  void named_counts_by_key(const char* /*name*/, const Counts& /*counts*/, NameOf&& /*name_of*/) {
    bytes_ += 4;
  }
  std::size_t bytes() const { return bytes_; }

 private:
  std::size_t bytes_ = 0;
};

template <class T>
std::size_t smallest_bytes() {
  using namespace field_codec_detail;
  if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T> || std::is_same_v<T, std::string> ||
                IsOptional<T>::value || IsVector<T>::value || FixedMatrix<T>) {
    std::string bytes;
    FieldWriter writer(&bytes);
    writer("", T{});
    return bytes.size();
  } else {
    FieldSize size;
    T value{};
    fields(size, value);
    return size.bytes();
  }
}

// Reads the fields of a value back; throws BadSnapshot, naming the field, at
// the first one that is cut short or out of its domain.
class FieldReader {
 public:
  // `version`: the format version of the bytes; a field added since a later
  // one is not in them and keeps its default.
  explicit FieldReader(std::string_view bytes,
                       std::uint32_t version = std::numeric_limits<std::uint32_t>::max())
      : bytes_(bytes), version_(version) {}

  template <class T>
  void operator()(const char* name, T& value) {
    using namespace field_codec_detail;
    if constexpr (std::is_same_v<T, bool>) {
      const std::uint64_t v = little(1);
      if (v > 1) throw BadSnapshot{std::string(name) + " is neither 0 nor 1"};
      value = v == 1;
    } else if constexpr (std::is_same_v<T, double>) {
      value = std::bit_cast<double>(little(8));
    } else if constexpr (std::is_integral_v<T>) {
      using Unsigned = std::make_unsigned_t<T>;
      value = static_cast<T>(static_cast<Unsigned>(little(sizeof(T))));
    } else if constexpr (std::is_same_v<T, std::string>) {
      const std::size_t size = count(1);
      value.assign(bytes_.substr(position_, size));
      position_ += size;
    } else if constexpr (IsOptional<T>::value) {
      bool present = false;
      (*this)((std::string(name) + " flag").c_str(), present);
      typename T::value_type v{};
      (*this)(name, v);
      value.reset();
      if (present) value = v;
    } else if constexpr (std::is_same_v<T, std::vector<bool>>) {
      value.assign(count(1), false);
      for (std::size_t k = 0; k < value.size(); ++k) {
        bool b = false;
        (*this)(name, b);
        value[k] = b;
      }
    } else if constexpr (IsVector<T>::value) {
      value.clear();
      value.resize(count(smallest_bytes<typename T::value_type>()));
      for (auto& item : value) (*this)(name, item);
    } else if constexpr (FixedMatrix<T>) {
      for (int i = 0; i < value.rows(); ++i) {
        for (int j = 0; j < value.cols(); ++j) (*this)(name, value(i, j));
      }
    } else {
      fields(*this, value);
    }
  }
  template <class Enum>
  void enumerated(const char* name, Enum& value, Enum last) {
    const std::uint64_t v = little(1);
    if (v > static_cast<std::uint64_t>(last)) {
      throw BadSnapshot{std::string(name) + " " + std::to_string(v) + " is unknown"};
    }
    value = static_cast<Enum>(v);
  }
  template <class Fields>
  void since(std::uint32_t version, Fields&& fields_of_version) {
    if (version_ >= version) fields_of_version();
  }
  // A name this build does not know is dropped; one it added stays 0.
  template <std::size_t N, class NameOf>
  void named_counts(const char* name, std::array<std::int64_t, N>& counts, NameOf&& name_of) {
    const std::size_t names = count(4 + 8);
    for (std::size_t k = 0; k < names; ++k) {
      std::string read_name;
      std::int64_t n = 0;
      (*this)(name, read_name);
      (*this)(name, n);
      for (std::size_t i = 0; i < N; ++i) {
        if (name_of(static_cast<int>(i)) == read_name) counts[i] = n;
      }
    }
  }
  template <class Key, std::size_t N, class NameOf>
  void named_counts_by_key(const char* name, std::map<Key, std::array<std::int64_t, N>>& counts,
                           NameOf&& name_of) {
    counts.clear();
    const std::size_t keys = count(sizeof(Key) + 4);
    for (std::size_t k = 0; k < keys; ++k) {
      Key key{};
      (*this)(name, key);
      named_counts(name, counts[key], name_of);
    }
  }

  bool at_end() const { return position_ == bytes_.size(); }

 private:
  // A count of items of at least `item_bytes` each: more than the bytes left
  // could hold is a corrupt count, refused before anything is allocated.
  std::size_t count(std::size_t item_bytes) {
    const std::uint64_t n = little(4);
    if (n * item_bytes > bytes_.size() - position_) throw BadSnapshot{"a count runs past the end"};
    return static_cast<std::size_t>(n);
  }
  std::uint64_t little(std::size_t bytes) {
    if (bytes_.size() - position_ < bytes) {
      throw BadSnapshot{"the payload ends in the middle of a field"};
    }
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < bytes; ++i) {
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[position_ + i])) << (8 * i);
    }
    position_ += bytes;
    return v;
  }
  std::string_view bytes_;
  std::uint32_t version_;
  std::size_t position_ = 0;
};

// A value's fields as bytes, and back: the whole of `bytes` must be the value.
template <class T>
std::string encode_fields(const T& value) {
  std::string bytes;
  FieldWriter writer(&bytes);
  writer("", value);
  return bytes;
}
template <class T>
T decode_fields(std::string_view bytes,
                std::uint32_t version = std::numeric_limits<std::uint32_t>::max()) {
  T value{};
  FieldReader reader(bytes, version);
  reader("", value);
  if (!reader.at_end()) throw BadSnapshot{"bytes left after the last field"};
  return value;
}

}  // namespace radbias::io
