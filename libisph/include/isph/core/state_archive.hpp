#pragma once
/// \file state_archive.hpp
/// The binary form of a run's state, for checkpoints: values and arrays written in order with
/// named sections, read back with every length and section checked. A reader never reads past
/// its buffer: a truncated or foreign file is a StateError naming what was expected, not garbage.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace isph {

/// A checkpoint that cannot be read or does not fit the run (truncated, corrupt, another scene).
struct StateError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Bitwise-copyable values: arithmetic types, enums and Eigen's fixed-size matrices of doubles
/// (plain arrays of their coefficients).
template <class T>
constexpr bool is_plain_state_v = std::is_trivially_copyable_v<T> ||
                                  (std::is_standard_layout_v<T> && requires {
                                    typename T::Scalar;
                                    requires std::is_same_v<typename T::Scalar, double>;
                                    requires sizeof(T) == sizeof(double) * T::SizeAtCompileTime;
                                  });

class StateWriter {
public:
  /// Starts a section; the reader must expect() the same name at the same place.
  void section(const std::string& name) { text(name); }
  template <class T>
  void value(const T& v) {
    static_assert(is_plain_state_v<T>);
    raw(&v, sizeof(T));
  }
  template <class T>
  void array(const std::vector<T>& v) {
    static_assert(is_plain_state_v<T>);
    value<std::uint64_t>(v.size());
    raw(v.data(), v.size() * sizeof(T));
  }
  void text(const std::string& s) {
    value<std::uint64_t>(s.size());
    raw(s.data(), s.size());
  }
  const std::string& bytes() const { return bytes_; }

private:
  void raw(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  std::string bytes_;
};

class StateReader {
public:
  /// Reads from `bytes` (kept alive by the caller); `what` names the source in errors.
  StateReader(const std::string& bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}

  /// Fails unless the next section is `name`.
  void expect(const std::string& name) {
    const std::string got = text();
    if (got != name)
      throw StateError(fmt("expected section '" + name + "', found '" + got.substr(0, 40) + "'"));
  }
  template <class T>
  T value() {
    static_assert(is_plain_state_v<T>);
    T v;
    raw(&v, sizeof(T));
    return v;
  }
  template <class T>
  void value(T& v) {
    v = value<T>();
  }
  template <class T>
  void array(std::vector<T>& v) {
    static_assert(is_plain_state_v<T>);
    const auto n = value<std::uint64_t>();
    if (n > (bytes_.size() - at_) / std::max<std::size_t>(sizeof(T), 1))
      throw StateError(fmt("an array is longer than the file"));
    v.resize(n);
    raw(v.data(), n * sizeof(T));
  }
  /// array() that must have `n` entries (one per particle, say).
  template <class T>
  void array(std::vector<T>& v, std::size_t n, const char* name) {
    array(v);
    if (v.size() != n)
      throw StateError(fmt(std::string(name) + " has " + std::to_string(v.size()) +
                           " entries, the run " + std::to_string(n)));
  }
  std::string text() {
    const auto n = value<std::uint64_t>();
    if (n > bytes_.size() - at_) throw StateError(fmt("a text is longer than the file"));
    std::string s(bytes_.data() + at_, n);
    at_ += n;
    return s;
  }
  bool done() const { return at_ == bytes_.size(); }
  /// The message `m` prefixed with the source.
  std::string fmt(const std::string& m) const { return what_ + ": " + m; }

private:
  void raw(void* p, std::size_t n) {
    if (n > bytes_.size() - at_) throw StateError(fmt("truncated (ends inside the state)"));
    if (n) std::memcpy(p, bytes_.data() + at_, n);
    at_ += n;
  }
  const std::string& bytes_;
  std::string what_;
  std::size_t at_ = 0;
};

/// Writes `payload` to `file` as a checkpoint: a magic word, the payload's length and its FNV-1a
/// checksum, then the payload; through `file`.tmp, flushed to disk and renamed into place, so
/// that a crash leaves either the old checkpoint or the new one whole.
void write_state_file(const std::filesystem::path& file, const std::string& payload);

/// The payload of a checkpoint written by write_state_file(); StateError when the file is missing,
/// not a checkpoint, truncated or fails its checksum.
std::string read_state_file(const std::filesystem::path& file);

} // namespace isph
