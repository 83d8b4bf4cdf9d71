#include "imanav/dds/writer_id.hpp"

namespace imanav::dds {

std::uint64_t writerIdFromName(std::string_view name) {
  // FNV-1a, 64 bit.
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace imanav::dds
