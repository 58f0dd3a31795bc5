#include "src/core/hash.h"

#include <fmt/format.h>

#include <cstdint>

namespace ninatune::core {

std::string HashText(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return fmt::format("{:016x}", h);
}

}  // namespace ninatune::core
