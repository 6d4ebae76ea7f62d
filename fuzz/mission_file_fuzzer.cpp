// libFuzzer target for mission files (docs/missions.md "Mission files"): the bytes are parsed from
// memory (YamlView::LoadString, no temp file) and judged by fuzz/mission_file_oracle.hpp. A finding
// prints what broke and aborts, so libFuzzer saves the input (scripts/fuzz.sh names the place).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mission_file_oracle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (const auto finding = arclmi::fuzz::CheckMissionText(text)) {
    std::fprintf(stderr, "mission_file_fuzzer: FINDING: %s\n", finding->c_str());
    std::abort();
  }
  return 0;
}
