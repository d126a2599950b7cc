// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer entry point for the file parsers of Core: every byte string must either parse
// or throw surfelkit::Error, never crash, read out of bounds, hit undefined behaviour,
// leak or ask for memory out of proportion to its size (scripts/fuzz.sh runs it under
// AddressSanitizer and UndefinedBehaviorSanitizer with a malloc limit). Any other
// exception escapes on purpose: a std::bad_alloc or std::out_of_range from a few bytes is
// a bug too. Compiled once per format, FUZZ_FORMAT naming the parser.
#include "common/Error.h"
#include "io/OffIO.h"
#include "io/PlyIO.h"
#include "io/PwnIO.h"
#include "retrieval/Classification.h"
#include "retrieval/GeodesicDistanceMatrix.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace surfelkit;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try
  {
#if FUZZ_FORMAT == 0
    parseOff(bytes, "input.off");
#elif FUZZ_FORMAT == 1
    parsePly(bytes, "input.ply");
#elif FUZZ_FORMAT == 2
    parsePwn(bytes, "input.xyz");
#elif FUZZ_FORMAT == 3
    parseCla(bytes, "input.cla");
#elif FUZZ_FORMAT == 4
    parseGdmDescriptor(bytes, "input.gdm");
#else
#error "FUZZ_FORMAT must be 0 (OFF), 1 (PLY), 2 (XYZ/PWN), 3 (CLA) or 4 (GDM)"
#endif
  }
  catch (const Error&)
  {
  }
  return 0;
}
