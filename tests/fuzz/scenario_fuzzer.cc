// libFuzzer target: scenario (see fuzz_entry_points.h for how the bytes are read).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tests/fuzz/fuzz_entry_points.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ninatune::fuzz::RunScenario(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
