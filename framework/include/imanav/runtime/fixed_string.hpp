#pragma once
// A string with inline storage, so messages stay trivially copyable and the
// hot path never allocates. Longer input is truncated.
#include <algorithm>
#include <array>
#include <cstddef>
#include <string_view>

namespace imanav {

template <std::size_t N>
class FixedString {
 public:
  FixedString() = default;
  FixedString(std::string_view s) { assign(s); }  // NOLINT: implicit by design
  FixedString(const char* s) { assign(s); }       // NOLINT: implicit by design
  FixedString& operator=(std::string_view s) { assign(s); return *this; }
  FixedString& operator=(const char* s) { assign(s); return *this; }

  void assign(std::string_view s) {
    const std::size_t n = std::min(s.size(), N - 1);
    std::copy_n(s.data(), n, data_.begin());
    data_[n] = '\0';
    size_ = static_cast<unsigned char>(n);
  }
  std::string_view view() const { return {data_.data(), size_}; }
  const char* c_str() const { return data_.data(); }
  bool empty() const { return size_ == 0; }
  static constexpr std::size_t capacity() { return N - 1; }

  friend bool operator==(const FixedString& a, const FixedString& b) { return a.view() == b.view(); }

 private:
  static_assert(N >= 2 && N <= 256, "FixedString holds 1..255 characters");
  std::array<char, N> data_{};
  unsigned char size_ = 0;
};

}  // namespace imanav
