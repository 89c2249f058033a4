// Checks of an Exodus file made before the Exodus library opens it (internal to
// core/io/Exodus*.cpp): the classic netCDF header's counts against the file size, so that a
// truncated or corrupt file is refused instead of read as zeros or crashing netCDF, and the
// attributes Exodus 6.02 reads into fixed-size fields.
#pragma once

#include <cstdint>
#include <string>

namespace shrike::exodus {

// Saturating products and sums of sizes read from a file.
inline uint64_t mulSat(uint64_t a, uint64_t b) {
  return (a != 0 && b > UINT64_MAX / a) ? UINT64_MAX : a * b;
}
inline uint64_t addSat(uint64_t a, uint64_t b) {
  return b > UINT64_MAX - a ? UINT64_MAX : a + b;
}

struct ClassicHeader {
  enum Kind { NotClassic, Corrupt, Parsed } kind = NotClassic;
  uint64_t required = 0;  // least file size holding all fixed-size data (Parsed only)
};

// Parses a classic (CDF-1, -2 or -5) header with every count checked against the file size.
ClassicHeader parseClassicHeader(const std::string& file);

// Refuses (InputError naming the file) attributes Exodus 6.02 would read past a fixed-size
// field.
void vetAttributes(const std::string& file);

}  // namespace shrike::exodus
