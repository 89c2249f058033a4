#include "core/io/ExodusHeader.hpp"

#include <exodusII.h>
#include <netcdf.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <fstream>
#include <vector>

#include "core/Error.hpp"

namespace shrike::exodus {
namespace {

// ------------------------------------------------------------------------------------------------
// Classic netCDF header check. netCDF opens a classic file whose data part is cut off and then
// reads zeros past its end, so a truncated mesh would load with zero coordinates. The header
// tells where each variable's data lives; the file must reach the end of the last fixed-size one
// (netCDF pads files to that size on close, even in no-fill mode).

class HeaderReader {
 public:
  HeaderReader(std::ifstream& in, uint64_t fileSize) : in_(in), size_(fileSize) {}
  bool u32(uint64_t& v) {
    unsigned char b[4];
    if (!in_.read(reinterpret_cast<char*>(b), 4)) return false;
    v = (uint64_t(b[0]) << 24) | (uint64_t(b[1]) << 16) | (uint64_t(b[2]) << 8) | b[3];
    return true;
  }
  bool u64(uint64_t& v) {
    uint64_t hi, lo;
    if (!u32(hi) || !u32(lo)) return false;
    v = (hi << 32) | lo;
    return true;
  }
  // Skips n bytes rounded up to 4; a length beyond the file is garbage, not a reason to seek.
  bool skipPadded(uint64_t n) {
    if (n > size_) return false;
    n = (n + 3) / 4 * 4;
    in_.seekg(std::streamoff(n), std::ios::cur);
    return bool(in_);
  }
  uint64_t size() const { return size_; }

 private:
  std::ifstream& in_;
  uint64_t size_;
};

uint64_t classicTypeSize(uint64_t t) {
  switch (t) {
    case NC_BYTE:
    case NC_CHAR:
    case NC_UBYTE:
      return 1;
    case NC_SHORT:
    case NC_USHORT:
      return 2;
    case NC_INT:
    case NC_FLOAT:
    case NC_UINT:
      return 4;
    case NC_DOUBLE:
    case NC_INT64:
    case NC_UINT64:
      return 8;
    default:
      return 0;
  }
}

}  // namespace

// Parses a classic (CDF-1, -2 or -5) header with every count checked against the file size.
// netCDF trusts those counts: a corrupt one makes nc_open allocate and clear gigabytes, so the
// header is vetted here before netCDF sees it.
ClassicHeader parseClassicHeader(const std::string& file) {
  ClassicHeader h;
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return h;
  const auto end = in.tellg();
  if (end < 4) return h;
  in.seekg(0);
  HeaderReader r(in, uint64_t(end));
  char magic[4];
  if (!in.read(magic, 4) || std::memcmp(magic, "CDF", 3) != 0) return h;
  const int version = magic[3];
  if (version != 1 && version != 2 && version != 5) return h;
  h.kind = ClassicHeader::Corrupt;
  auto count = [&](uint64_t& v) { return version == 5 ? r.u64(v) : r.u32(v); };
  auto offset = [&](uint64_t& v) { return version == 1 ? r.u32(v) : r.u64(v); };
  // Every list entry takes at least 4 header bytes, so a larger count is garbage.
  auto plausible = [&](uint64_t n) { return n <= r.size() / 4; };

  uint64_t numRecs = 0;
  if (!count(numRecs)) return h;

  auto skipName = [&]() {
    uint64_t len;
    return count(len) && r.skipPadded(len);
  };
  auto skipAttributes = [&]() {
    uint64_t tag, n;
    if (!r.u32(tag) || !count(n) || (tag != 0 && tag != 0x0C) || !plausible(n)) return false;
    for (uint64_t i = 0; i < n; ++i) {
      uint64_t type, len;
      if (!skipName() || !r.u32(type) || !count(len)) return false;
      const uint64_t ts = classicTypeSize(type);
      if (ts == 0 || len > r.size() || !r.skipPadded(len * ts)) return false;
    }
    return true;
  };

  uint64_t tag, n;
  if (!r.u32(tag) || !count(n) || (tag != 0 && tag != 0x0A) || !plausible(n)) return h;
  std::vector<uint64_t> dimLen(n);
  for (auto& d : dimLen)
    if (!skipName() || !count(d)) return h;
  if (!skipAttributes()) return h;
  if (!r.u32(tag) || !count(n) || (tag != 0 && tag != 0x0B) || !plausible(n)) return h;

  struct Var {
    uint64_t begin, bytes;  // bytes: the whole variable, or one record of a record variable
    bool record;
  };
  std::vector<Var> vars;
  for (uint64_t v = 0; v < n; ++v) {
    uint64_t ndims;
    if (!skipName() || !count(ndims) || !plausible(ndims)) return h;
    Var var{0, 1, false};
    for (uint64_t d = 0; d < ndims; ++d) {
      uint64_t id;
      if (!count(id) || id >= dimLen.size()) return h;
      if (d == 0 && dimLen[id] == 0)
        var.record = true;
      else
        var.bytes = mulSat(var.bytes, dimLen[id]);
    }
    uint64_t type, vsize;
    if (!skipAttributes() || !r.u32(type) || !count(vsize) || !offset(var.begin)) return h;
    const uint64_t ts = classicTypeSize(type);
    if (ts == 0) return h;
    var.bytes = mulSat(var.bytes, ts);
    vars.push_back(var);
  }
  const auto headerEnd = in.tellg();
  if (headerEnd < 0) return h;

  // Only fixed-size variables count: they hold the mesh, and they are all that is read. A results
  // file whose last time step was cut short by a crash thus still reads as a mesh.
  uint64_t required = 0;
  for (const auto& v : vars) {
    if (v.begin < uint64_t(headerEnd)) return h;  // data never overlaps the header
    if (!v.record) required = std::max(required, addSat(v.begin, v.bytes));
  }
  h.kind = ClassicHeader::Parsed;
  h.required = required;
  return h;
}

// Exodus 6.02 reads some attributes into fixed-size fields without checking their length, so a
// corrupt file could overwrite its stack; those are checked through netCDF before Exodus opens
// the file.
void vetAttributes(const std::string& file) {
  int nc = -1;
  // Failing here rather than in ex_open also keeps Exodus from printing its netCDF-4 complaint.
  if (const int rc = nc_open(file.c_str(), NC_NOWRITE, &nc); rc != NC_NOERR)
    throw InputError("Exodus file '" + file +
                     "': not a readable Exodus II file: " + nc_strerror(rc));
  struct Close {
    int id;
    ~Close() { nc_close(id); }
  } close{nc};
  auto bad = [&](const std::string& what) {
    throw InputError("Exodus file '" + file + "': " + what + "; the file is corrupt");
  };
  // The scalars ex_open reads (with the blank-separated spellings of old files).
  for (const char* att :
       {"api_version", "api version", "version", "floating_point_word_size",
        "floating point word size", "file_size", "maximum_name_length", "int64_status"}) {
    size_t len = 0;
    if (nc_inq_attlen(nc, NC_GLOBAL, att, &len) == NC_NOERR && len > 1)
      bad("global attribute '" + std::string(att) + "' has " + std::to_string(len) +
          " values where one is expected");
  }
  int nvars = 0;
  if (nc_inq_nvars(nc, &nvars) != NC_NOERR) return;
  for (int v = 0; v < nvars; ++v) {
    size_t len = 0;
    if (nc_inq_attlen(nc, v, "elem_type", &len) != NC_NOERR || len <= MAX_STR_LENGTH + 1) continue;
    char name[NC_MAX_NAME + 1] = {0};
    nc_inq_varname(nc, v, name);
    bad("the element type of variable '" + std::string(name) + "' is " + std::to_string(len) +
        " characters long, Exodus allows " + std::to_string(MAX_STR_LENGTH));
  }
}

}  // namespace shrike::exodus
