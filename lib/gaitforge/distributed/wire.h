#pragma once
// Packing values into the byte strings ranks send each other (distributed/cluster.h).
// Numbers go as their bytes, so a double arrives with every bit it left with; the ranks of a
// job run the same binary on the same kind of machine (doc/distributed.md), so byte order and
// sizes agree.
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "gaitforge/core/error.h"

namespace gaitforge::distributed {

class WireWriter {
 public:
  template <class T>
  WireWriter& put(T value) {
    static_assert(std::is_arithmetic_v<T>, "only numbers go as bytes");
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
    return *this;
  }
  WireWriter& put(const std::string& text) {
    put<std::uint64_t>(text.size());
    bytes_ += text;
    return *this;
  }
  WireWriter& put(const std::vector<double>& values) {
    put<std::uint64_t>(values.size());
    bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
    return *this;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Reads what a WireWriter wrote, in the same order; a message cut short throws Error.
class WireReader {
 public:
  explicit WireReader(const std::string& bytes) : bytes_(bytes) {}

  template <class T>
  T get() {
    static_assert(std::is_arithmetic_v<T>, "only numbers go as bytes");
    T value;
    std::memcpy(&value, take(sizeof value), sizeof value);
    return value;
  }
  std::string getString() {
    const auto length = get<std::uint64_t>();
    return std::string(take(length), length);
  }
  std::vector<double> getDoubles() {
    const auto count = get<std::uint64_t>();
    GF_CHECK(count <= bytes_.size() / sizeof(double), "a message holds fewer numbers than it says");
    std::vector<double> values(count);
    std::memcpy(values.data(), take(count * sizeof(double)), count * sizeof(double));
    return values;
  }
  bool atEnd() const { return at_ == bytes_.size(); }

 private:
  const char* take(std::size_t n) {
    GF_CHECK(n <= bytes_.size() - at_, "a message from another rank is cut short");
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }

  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace gaitforge::distributed
