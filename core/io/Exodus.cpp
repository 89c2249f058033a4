#include "core/io/Exodus.hpp"

#include "core/Error.hpp"

#include <exodusII.h>
#include <netcdf.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <new>
#include <set>
#include <stdexcept>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace shrike {
namespace {

// Room for any name the library can return: we never raise its read length beyond NC_MAX_NAME.
constexpr size_t kNameBuffer = NC_MAX_NAME + 2;

// The library keeps its last message for ex_get_err even with EX_VERBOSE off.
std::string libraryMessage() {
  const char* msg = nullptr;
  const char* func = nullptr;
  int code = 0;
  ex_get_err(&msg, &func, &code);
  std::string s = (msg && *msg) ? msg : "unknown Exodus error";
  // Codes between the Exodus-specific ones are netCDF errors or errno values.
  if (code != 0 && code > -1000 && code < 1000) {
    const std::string detail = nc_strerror(code);
    if (detail != "Unknown Error") s += " (" + detail + ")";
  }
  return s;
}

// Library messages go to ex_get_err only; EX_ABORT stays off so a bad file cannot exit() us.
void quietLibrary() {
  ex_opts(EX_DEFAULT);
}

std::string trimmed(const char* s) {
  std::string r(s);
  while (!r.empty() && (std::isspace((unsigned char)r.back()) || r.back() == '\0')) r.pop_back();
  size_t b = 0;
  while (b < r.size() && std::isspace((unsigned char)r[b])) ++b;
  return r.substr(b);
}

std::string upper(std::string s) {
  for (auto& c : s) c = char(std::toupper((unsigned char)c));
  return s;
}

class FileCloser {
 public:
  explicit FileCloser(int id) : id_(id) {}
  ~FileCloser() {
    if (id_ >= 0) ex_close(id_);
  }
  int release() {
    const int id = id_;
    id_ = -1;
    return id;
  }
  FileCloser(const FileCloser&) = delete;
  FileCloser& operator=(const FileCloser&) = delete;

 private:
  int id_;
};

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

uint64_t mulSat(uint64_t a, uint64_t b) {
  return (a != 0 && b > UINT64_MAX / a) ? UINT64_MAX : a * b;
}
uint64_t addSat(uint64_t a, uint64_t b) {
  return b > UINT64_MAX - a ? UINT64_MAX : a + b;
}

struct ClassicHeader {
  enum Kind { NotClassic, Corrupt, Parsed } kind = NotClassic;
  uint64_t required = 0;  // least file size holding all fixed-size data (Parsed only)
};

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

// ------------------------------------------------------------------------------------------------
// Reading

class Reader {
 public:
  Reader(const std::string& file, int id) : file_(file), id_(id) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("Exodus file '" + file_ + "': " + what);
  }
  void check(int rc, const std::string& what) const {
    if (rc < 0) fail("cannot read " + what + ": " + libraryMessage());
  }

  bool hasVariable(const std::string& var) const {
    int varid;
    return nc_inq_varid(id_, var.c_str(), &varid) == NC_NOERR;
  }

  // The library reads whole netCDF variables into our buffers, sized from other dimensions; a
  // file whose variable shapes disagree with them must be rejected before it overruns a buffer.
  // A buffer is only allocated once a variable of its size exists: the truncation check then
  // guarantees the file really holds that much, so corrupt counts cannot exhaust memory.
  void checkLength(const std::string& var, uint64_t expected, const std::string& what,
                   bool required) const {
    int varid, ndims;
    if (nc_inq_varid(id_, var.c_str(), &varid) != NC_NOERR) {
      if (required) fail(what + ": the file has no variable '" + var + "'");
      return;  // optional data the library substitutes (id maps, names)
    }
    if (nc_inq_varndims(id_, varid, &ndims) != NC_NOERR || ndims < 0 || ndims > NC_MAX_VAR_DIMS)
      fail("cannot inquire variable '" + var + "' (" + what + ")");
    int dims[NC_MAX_VAR_DIMS];
    if (nc_inq_vardimid(id_, varid, dims) != NC_NOERR)
      fail("cannot inquire variable '" + var + "' (" + what + ")");
    // Record variables are not covered by the truncation check, and no mesh data is one.
    int unlimited = -1;
    if (ndims > 0 && nc_inq_unlimdim(id_, &unlimited) == NC_NOERR && dims[0] == unlimited)
      fail(what + ": variable '" + var + "' is a time-dependent one; the file is corrupt");
    uint64_t len = 1;
    for (int d = 0; d < ndims; ++d) {
      size_t l = 0;
      if (nc_inq_dimlen(id_, dims[d], &l) != NC_NOERR)
        fail("cannot inquire variable '" + var + "' (" + what + ")");
      len = mulSat(len, l);
    }
    if (len != expected)
      fail(what + ": variable '" + var + "' holds " + std::to_string(len) + " values where " +
           std::to_string(expected) + " are expected; the file is corrupt");
  }

  int count(int64_t n, const std::string& what) const {
    if (n < 0 || n > INT_MAX) fail("implausible " + what + " " + std::to_string(n));
    return int(n);
  }

  std::string name(ex_entity_type type, int64_t entity) const {
    char buf[kNameBuffer];
    std::memset(buf, 0, sizeof buf);
    check(ex_get_name(id_, type, entity, buf), "a name");
    return trimmed(buf);
  }

 private:
  const std::string& file_;
  int id_;
};

bool elementType(const std::string& name, int64_t nodes, ElementType& type) {
  const std::string t = upper(name);
  if ((t == "HEX" || t == "HEX8" || t == "HEXAHEDRON") && nodes == 8) {
    type = ElementType::Hex8;
  } else if ((t == "SHELL" || t == "SHELL4" || t == "QUAD" || t == "QUAD4") && nodes == 4) {
    type = ElementType::Shell4;
  } else if ((t == "SPHERE" || t == "SPHERE1") && nodes == 1) {
    type = ElementType::Sphere;
  } else {
    return false;
  }
  return true;
}

// Exodus numbers the faces of a hex 1-6; a shell has its two faces 1-2 and its edges 3-6.
int maxSide(ElementType t) {
  return t == ElementType::Sphere ? 1 : 6;
}

template <class T>
void checkUniqueIds(const Reader& r, const std::vector<T>& ids, const std::string& what) {
  std::set<T> seen;
  for (auto id : ids)
    if (!seen.insert(id).second) r.fail(what + " id " + std::to_string(id) + " appears twice");
}

// Opens `file` for reading with 64-bit API integers (ids and counts of any file fit, whatever
// the file stores); InputError when it is not a readable Exodus file.
int openForReading(const std::string& file) {
  quietLibrary();
  int cpuWordSize = sizeof(double), ioWordSize = 0;
  float version = 0;
  const int id =
      ex_open(file.c_str(), EX_READ | EX_ALL_INT64_API, &cpuWordSize, &ioWordSize, &version);
  if (id < 0)
    throw InputError("Exodus file '" + file +
                     "': not a readable Exodus II file: " + libraryMessage());
  return id;
}

MeshData readMesh(const std::string& file) {
  if (std::FILE* probe = std::fopen(file.c_str(), "rb")) {
    std::fclose(probe);
  } else {
    throw InputError("Exodus file '" + file + "': cannot open it: " + std::strerror(errno));
  }
  {
    const ClassicHeader header = parseClassicHeader(file);
    uint64_t size = 0;
    {
      std::ifstream in(file, std::ios::binary | std::ios::ate);
      if (in) size = uint64_t(in.tellg());
    }
    if (header.kind == ClassicHeader::Corrupt)
      throw InputError("Exodus file '" + file + "': its netCDF header is truncated or corrupt");
    if (header.kind == ClassicHeader::Parsed && header.required > size)
      throw InputError("Exodus file '" + file + "': the file is truncated or corrupt: it has " +
                       std::to_string(size) + " bytes, its header describes " +
                       (header.required == UINT64_MAX ? std::string("far more")
                                                      : std::to_string(header.required)));
  }
  vetAttributes(file);
  const int id = openForReading(file);
  FileCloser closer(id);
  Reader r(file, id);

  // Names as long as the file's name width allows (its "used" attribute may understate them),
  // capped where our buffers end.
  const int64_t width = std::max(ex_inquire_int(id, EX_INQ_DB_MAX_USED_NAME_LENGTH),
                                 ex_inquire_int(id, EX_INQ_DB_MAX_ALLOWED_NAME_LENGTH));
  ex_set_max_name_length(id, int(std::min<int64_t>(std::max<int64_t>(width, 32), NC_MAX_NAME)));

  // ex_get_init_ext copies the title into a fixed 81-byte field; a longer one is truncated there.
  ex_init_params p;
  std::memset(&p, 0, sizeof p);
  r.check(ex_get_init_ext(id, &p), "the header (ex_get_init)");
  MeshData mesh;
  p.title[MAX_LINE_LENGTH] = '\0';
  mesh.title = trimmed(p.title);
  if (p.num_dim < 1 || p.num_dim > 3) r.fail("implausible dimension " + std::to_string(p.num_dim));
  if (p.num_dim < 3)
    r.fail("is a " + std::to_string(p.num_dim) + "-D mesh (num_dim = " + std::to_string(p.num_dim) +
           "): Shrike reads 3-D meshes only; write the mesh with x, y and z coordinates");
  const int dim = int(p.num_dim);
  const int numNodes = r.count(p.num_nodes, "node count");
  const int numElems = r.count(p.num_elem, "element count");
  const int numBlocks = r.count(p.num_elem_blk, "element block count");
  const int numNodeSets = r.count(p.num_node_sets, "node set count");
  const int numSideSets = r.count(p.num_side_sets, "side set count");

  // Coordinates, stored per direction (large model) or as one array (normal model).
  if (numNodes > 0) {
    if (r.hasVariable("coord")) {  // the old "normal model" stores one [dim][node] array
      r.checkLength("coord", uint64_t(dim) * numNodes, "node coordinates", true);
    } else {
      const char* names[3] = {"coordx", "coordy", "coordz"};
      for (int d = 0; d < dim; ++d) r.checkLength(names[d], numNodes, "node coordinates", true);
    }
    mesh.x.assign(numNodes, 0.0);
    mesh.y.assign(numNodes, 0.0);
    mesh.z.assign(numNodes, 0.0);
    r.check(ex_get_coord(id, mesh.x.data(), dim > 1 ? mesh.y.data() : nullptr,
                         dim > 2 ? mesh.z.data() : nullptr),
            "the node coordinates");
    for (int i = 0; i < numNodes; ++i)
      if (!std::isfinite(mesh.x[i]) || !std::isfinite(mesh.y[i]) || !std::isfinite(mesh.z[i]))
        r.fail("node " + std::to_string(i + 1) + " has a non-finite coordinate");
  }

  // Node id map; the library supplies 1..n when the file has none.
  {
    std::vector<int64_t> ids(numNodes);
    r.checkLength("node_num_map", numNodes, "the node id map", false);
    if (numNodes > 0) r.check(ex_get_id_map(id, EX_NODE_MAP, ids.data()), "the node id map");
    checkUniqueIds(r, ids, "node");  // results, sets and messages name nodes by id
    mesh.nodeIds.assign(ids.begin(), ids.end());
  }

  // Element blocks, in file order.
  r.checkLength("eb_prop1", numBlocks, "the element block ids", numBlocks > 0);
  std::vector<int64_t> blockIds(numBlocks);
  if (numBlocks > 0) r.check(ex_get_ids(id, EX_ELEM_BLOCK, blockIds.data()), "the block ids");
  checkUniqueIds(r, blockIds, "element block");
  int64_t elementsSoFar = 0;
  for (int b = 0; b < numBlocks; ++b) {
    const int64_t bid = blockIds[b];
    if (bid < INT_MIN || bid > INT_MAX) r.fail("block id " + std::to_string(bid) + " is too large");
    MeshBlock block;
    block.id = int(bid);
    block.name = r.name(EX_ELEM_BLOCK, bid);
    if (block.name.empty()) block.name = "block_" + std::to_string(bid);
    for (const auto& other : mesh.blocks)
      if (other.name == block.name)
        r.fail("blocks " + std::to_string(other.id) + " and " + std::to_string(bid) +
               " have the same name '" + block.name + "': parts name blocks, so names must differ");
    const std::string where = "block " + std::to_string(bid) + " '" + block.name + "'";

    char typeName[kNameBuffer];
    std::memset(typeName, 0, sizeof typeName);
    int64_t nel = 0, npe = 0, ned = 0, nfa = 0, nat = 0;
    r.check(ex_get_block(id, EX_ELEM_BLOCK, bid, typeName, &nel, &npe, &ned, &nfa, &nat),
            where + " parameters");
    const std::string type = trimmed(typeName);
    const int numEl = r.count(nel, where + " element count");
    r.count(npe, where + " nodes per element");
    const int numAttr = r.count(nat, where + " attribute count");
    if (!elementType(type, npe, block.type)) {
      // An empty block holds nothing to misread (decomposed meshes carry such "NULL" blocks).
      if (numEl != 0)
        r.fail(where + " has element type '" + type + "' with " + std::to_string(npe) +
               " nodes per element, which is not supported; supported are 'HEX8' (also HEX, "
               "HEXAHEDRON) with 8 nodes, 'SHELL4' (also SHELL, QUAD4, QUAD) with 4 nodes and "
               "'SPHERE' with 1 node, in any letter case");
      npe = nodesPerElement(block.type);
    }
    if (elementsSoFar + numEl > numElems)
      r.fail("the element blocks hold more elements than the header's " + std::to_string(numElems));

    const std::string index = std::to_string(b + 1);  // Exodus' internal variable numbering
    if (numEl > 0) {
      const uint64_t len = uint64_t(numEl) * uint64_t(npe);
      r.checkLength("connect" + index, len, where + " connectivity", true);
      std::vector<int64_t> conn(len);
      r.check(ex_get_conn(id, EX_ELEM_BLOCK, bid, conn.data(), nullptr, nullptr),
              where + " connectivity");
      block.connectivity.resize(len);
      for (uint64_t k = 0; k < len; ++k) {
        if (conn[k] < 1 || conn[k] > numNodes)
          r.fail(where + " connectivity out of range: element " + std::to_string(k / npe + 1) +
                 " node " + std::to_string(k % npe + 1) + " is " + std::to_string(conn[k]) +
                 ", the file has nodes 1.." + std::to_string(numNodes));
        block.connectivity[k] = int(conn[k] - 1);
      }
    }
    if (numAttr > 0) {
      // Values need the attribute array; names alone may describe an empty block's attributes.
      if (numEl > 0)
        r.checkLength("attrib" + index, uint64_t(numEl) * uint64_t(numAttr), where + " attributes",
                      true);
      else if (!r.hasVariable("attrib_name" + index))
        r.fail(where + " declares " + std::to_string(numAttr) + " attributes the file lacks");
      std::vector<std::vector<char>> buffers(numAttr, std::vector<char>(kNameBuffer, '\0'));
      std::vector<char*> names(numAttr);
      for (int a = 0; a < numAttr; ++a) names[a] = buffers[a].data();
      r.check(ex_get_attr_names(id, EX_ELEM_BLOCK, bid, names.data()), where + " attribute names");
      for (int a = 0; a < numAttr; ++a) {
        std::string n = trimmed(names[a]);
        block.attributeNames.push_back(n.empty() ? "attribute_" + std::to_string(a + 1) : n);
      }
      if (numEl > 0) {
        block.attributes.assign(uint64_t(numEl) * uint64_t(numAttr), 0.0);
        r.check(ex_get_attr(id, EX_ELEM_BLOCK, bid, block.attributes.data()),
                where + " attributes");
      }
    }
    elementsSoFar += numEl;
    mesh.blocks.push_back(std::move(block));
  }
  if (elementsSoFar != numElems)
    r.fail("the element blocks hold " + std::to_string(elementsSoFar) +
           " elements but the header says " + std::to_string(numElems));

  // Element id map, split over the blocks.
  {
    std::vector<int64_t> ids(numElems);
    r.checkLength("elem_num_map", numElems, "the element id map", false);
    if (numElems > 0) r.check(ex_get_id_map(id, EX_ELEM_MAP, ids.data()), "the element id map");
    checkUniqueIds(r, ids, "element");
    size_t k = 0;
    for (auto& b : mesh.blocks)
      for (int e = 0; e < b.numElements(); ++e) b.elementIds.push_back(ids[k++]);
  }

  // Element types by position in the block concatenation, to check side numbers.
  std::vector<ElementType> typeOf;
  typeOf.reserve(numElems);
  for (const auto& b : mesh.blocks) typeOf.insert(typeOf.end(), b.numElements(), b.type);

  r.checkLength("ns_prop1", numNodeSets, "the node set ids", numNodeSets > 0);
  std::vector<int64_t> setIds(numNodeSets);
  if (numNodeSets > 0) r.check(ex_get_ids(id, EX_NODE_SET, setIds.data()), "the node set ids");
  checkUniqueIds(r, setIds, "node set");
  for (int s = 0; s < numNodeSets; ++s) {
    NodeSetData set;
    const int64_t sid = setIds[s];
    if (sid < INT_MIN || sid > INT_MAX) r.fail("node set id " + std::to_string(sid) + " too large");
    set.id = int(sid);
    set.name = r.name(EX_NODE_SET, sid);
    if (set.name.empty()) set.name = "nodeset_" + std::to_string(sid);
    const std::string where = "node set " + std::to_string(sid) + " '" + set.name + "'";
    int64_t n = 0, ndf = 0;
    r.check(ex_get_set_param(id, EX_NODE_SET, sid, &n, &ndf), where + " parameters");
    const int len = r.count(n, where + " size");
    if (len > 0) {
      r.checkLength("node_ns" + std::to_string(s + 1), len, where, true);
      std::vector<int64_t> nodes(len);
      r.check(ex_get_set(id, EX_NODE_SET, sid, nodes.data(), nullptr), where);
      for (int k = 0; k < len; ++k) {
        if (nodes[k] < 1 || nodes[k] > numNodes)
          r.fail(where + " entry " + std::to_string(k + 1) + " is node " +
                 std::to_string(nodes[k]) + ", the file has nodes 1.." + std::to_string(numNodes));
        set.nodes.push_back(int(nodes[k] - 1));
      }
    }
    mesh.nodeSets.push_back(std::move(set));
  }

  r.checkLength("ss_prop1", numSideSets, "the side set ids", numSideSets > 0);
  setIds.assign(numSideSets, 0);
  if (numSideSets > 0) r.check(ex_get_ids(id, EX_SIDE_SET, setIds.data()), "the side set ids");
  checkUniqueIds(r, setIds, "side set");
  for (int s = 0; s < numSideSets; ++s) {
    SideSetData set;
    const int64_t sid = setIds[s];
    if (sid < INT_MIN || sid > INT_MAX) r.fail("side set id " + std::to_string(sid) + " too large");
    set.id = int(sid);
    set.name = r.name(EX_SIDE_SET, sid);
    if (set.name.empty()) set.name = "sideset_" + std::to_string(sid);
    const std::string where = "side set " + std::to_string(sid) + " '" + set.name + "'";
    int64_t n = 0, ndf = 0;
    r.check(ex_get_set_param(id, EX_SIDE_SET, sid, &n, &ndf), where + " parameters");
    const int len = r.count(n, where + " size");
    if (len > 0) {
      r.checkLength("elem_ss" + std::to_string(s + 1), len, where + " elements", true);
      r.checkLength("side_ss" + std::to_string(s + 1), len, where + " sides", true);
      std::vector<int64_t> elems(len), sides(len);
      r.check(ex_get_set(id, EX_SIDE_SET, sid, elems.data(), sides.data()), where);
      for (int k = 0; k < len; ++k) {
        if (elems[k] < 1 || elems[k] > numElems)
          r.fail(where + " entry " + std::to_string(k + 1) + " is element " +
                 std::to_string(elems[k]) + ", the file has elements 1.." +
                 std::to_string(numElems));
        const int limit = maxSide(typeOf[elems[k] - 1]);
        if (sides[k] < 1 || sides[k] > limit)
          r.fail(where + " entry " + std::to_string(k + 1) + " has side " +
                 std::to_string(sides[k]) + " on a " + exodusName(typeOf[elems[k] - 1]) +
                 " element, valid are 1.." + std::to_string(limit));
        set.elements.push_back(int(elems[k] - 1));
        set.sides.push_back(int(sides[k]));
      }
    }
    mesh.sideSets.push_back(std::move(set));
  }
  return mesh;
}

// ------------------------------------------------------------------------------------------------
// Writing

[[noreturn]] void writeFail(const std::string& file, const std::string& what) {
  throw RunError("Exodus file '" + file + "': " + what);
}

void writeCheck(int rc, const std::string& file, const std::string& what) {
  if (rc < 0) writeFail(file, what + " failed: " + libraryMessage());
}

void checkIdRange(long long v, const std::string& file, const std::string& what) {
  // The files are written with 32-bit integers, which every Exodus reader understands.
  if (v < INT_MIN || v > INT_MAX)
    writeFail(file, what + " " + std::to_string(v) + " does not fit the file's 32-bit integers");
}

// Rejects a mesh the file could not represent before the file is created, so that a bad mesh
// never clobbers an existing file.
void validateMesh(const std::string& file, const MeshData& m, const ExodusLayout* layout) {
  auto bad = [&](const std::string& what) { writeFail(file, "cannot write the mesh: " + what); };
  const int nn = m.numNodes();
  if (m.y.size() != m.x.size() || m.z.size() != m.x.size()) bad("coordinate arrays differ in size");
  if (!m.nodeIds.empty() && int(m.nodeIds.size()) != nn) bad("node id map size != node count");
  for (auto v : m.nodeIds) checkIdRange(v, file, "node id");
  std::set<int> ids;
  for (const auto& b : m.blocks) {
    const std::string where = "block " + std::to_string(b.id) + " '" + b.name + "'";
    if (!ids.insert(b.id).second) bad("block id " + std::to_string(b.id) + " appears twice");
    const int npe = nodesPerElement(b.type);
    if (b.connectivity.size() % npe != 0)
      bad(where + " connectivity size is no multiple of " + std::to_string(npe));
    for (auto c : b.connectivity)
      if (c < 0 || c >= nn) bad(where + " references node " + std::to_string(c));
    if (b.attributes.size() != size_t(b.numElements()) * b.attributeNames.size())
      bad(where + " attribute values != elements x attribute names");
    if (!b.elementIds.empty() && int(b.elementIds.size()) != b.numElements())
      bad(where + " element id map size != element count");
    for (auto v : b.elementIds) checkIdRange(v, file, "element id");
  }
  const int ne = m.numElements();
  ids.clear();
  for (const auto& s : m.nodeSets) {
    if (!ids.insert(s.id).second) bad("node set id " + std::to_string(s.id) + " appears twice");
    for (auto n : s.nodes)
      if (n < 0 || n >= nn)
        bad("node set " + std::to_string(s.id) + " references node " + std::to_string(n));
  }
  ids.clear();
  for (const auto& s : m.sideSets) {
    if (!ids.insert(s.id).second) bad("side set id " + std::to_string(s.id) + " appears twice");
    if (s.elements.size() != s.sides.size())
      bad("side set " + std::to_string(s.id) + " has different element and side counts");
    for (auto e : s.elements)
      if (e < 0 || e >= ne)
        bad("side set " + std::to_string(s.id) + " references element " + std::to_string(e));
  }
  if (layout && !layout->truth.empty()) {
    if (layout->truth.size() != m.blocks.size()) bad("the truth table needs one row per block");
    for (const auto& row : layout->truth)
      if (row.size() != layout->element.size())
        bad("the truth table needs one column per element variable");
  }
}

// The library takes names as char** but only reads them.
std::vector<char*> charPointers(const std::vector<std::string>& names) {
  std::vector<char*> p;
  for (const auto& n : names) p.push_back(const_cast<char*>(n.c_str()));
  return p;
}

// Creates `file` and writes the mesh and, with a layout, the results variable definitions.
// Everything is defined before bulk data goes in so that netCDF does not move data around.
int createFile(const std::string& file, const MeshData& m, const ExodusLayout* layout,
               std::vector<std::vector<int>>* truthOut) {
  validateMesh(file, m, layout);
  quietLibrary();
  int cpuWordSize = sizeof(double), ioWordSize = sizeof(double);
  const int id = ex_create(file.c_str(), EX_CLOBBER, &cpuWordSize, &ioWordSize);
  if (id < 0) writeFail(file, "cannot create the file: " + libraryMessage());
  FileCloser closer(id);
  auto check = [&](int rc, const std::string& what) { writeCheck(rc, file, what); };

  // The default name length is 32; longer names would be cut.
  size_t longest = 32;
  auto consider = [&](const std::string& s) { longest = std::max(longest, s.size()); };
  for (const auto& b : m.blocks) {
    consider(b.name);
    for (const auto& a : b.attributeNames) consider(a);
  }
  for (const auto& s : m.nodeSets) consider(s.name);
  for (const auto& s : m.sideSets) consider(s.name);
  if (layout) {
    for (const auto& n : layout->nodal) consider(n);
    for (const auto& n : layout->element) consider(n);
    for (const auto& n : layout->global) consider(n);
  }
  if (longest > NC_MAX_NAME)
    writeFail(file, "a name is longer than " + std::to_string(NC_MAX_NAME));
  if (longest > 32) check(ex_set_max_name_length(id, int(longest)), "setting the name length");

  const int nn = m.numNodes();
  const int ne = m.numElements();
  const int nb = int(m.blocks.size());
  check(ex_put_init(id, m.title.substr(0, MAX_LINE_LENGTH).c_str(), 3, nn, ne, nb,
                    int(m.nodeSets.size()), int(m.sideSets.size())),
        "writing the header (ex_put_init)");

  // Exodus defines blocks, sets and variables one define pass at a time; each pass that outgrows
  // the classic netCDF header moves all data behind it. Reserving header space once the first
  // variables exist keeps the data in place (the Exodus file id is the netCDF id).
  {
    size_t header = 16384 + 512 * m.blocks.size() + 256 * (m.nodeSets.size() + m.sideSets.size());
    if (layout)
      header += 128 * (layout->nodal.size() + layout->global.size() +
                       layout->element.size() * (m.blocks.size() + 1));
    if (nc_redef(id) != NC_NOERR || nc__enddef(id, header, 4, 0, 4) != NC_NOERR)
      writeFail(file, "reserving header space failed");
  }

  for (const auto& b : m.blocks)
    check(ex_put_block(id, EX_ELEM_BLOCK, b.id, exodusName(b.type), b.numElements(),
                       nodesPerElement(b.type), 0, 0, int(b.attributeNames.size())),
          "defining block " + std::to_string(b.id));
  for (const auto& s : m.nodeSets)
    check(ex_put_set_param(id, EX_NODE_SET, s.id, int64_t(s.nodes.size()), 0),
          "defining node set " + std::to_string(s.id));
  for (const auto& s : m.sideSets)
    check(ex_put_set_param(id, EX_SIDE_SET, s.id, int64_t(s.elements.size()), 0),
          "defining side set " + std::to_string(s.id));

  if (layout) {
    // Empty blocks get no variables: Exodus defines no element dimension for them.
    std::vector<std::vector<int>> truth(nb, std::vector<int>(layout->element.size(), 1));
    for (int b = 0; b < nb; ++b)
      for (size_t v = 0; v < layout->element.size(); ++v) {
        if (!layout->truth.empty()) truth[b][v] = layout->truth[b][v] ? 1 : 0;
        if (m.blocks[b].numElements() == 0) truth[b][v] = 0;
      }
    std::vector<int> table;
    for (const auto& row : truth) table.insert(table.end(), row.begin(), row.end());
    ex_var_params vp;
    std::memset(&vp, 0, sizeof vp);
    vp.num_glob = int(layout->global.size());
    vp.num_node = int(layout->nodal.size());
    vp.num_elem = int(layout->element.size());
    vp.elem_var_tab = table.empty() ? nullptr : table.data();
    if (vp.num_glob + vp.num_node + vp.num_elem > 0)
      check(ex_put_all_var_param_ext(id, &vp), "defining the result variables");
    auto putVarNames = [&](ex_entity_type type, const std::vector<std::string>& names,
                           const std::string& what) {
      if (names.empty()) return;
      auto p = charPointers(names);
      check(ex_put_variable_names(id, type, int(p.size()), p.data()), what);
    };
    putVarNames(EX_GLOBAL, layout->global, "writing the global variable names");
    putVarNames(EX_NODAL, layout->nodal, "writing the nodal variable names");
    putVarNames(EX_ELEM_BLOCK, layout->element, "writing the element variable names");
    if (truthOut) *truthOut = truth;
  }

  if (nn > 0) {
    check(ex_put_coord(id, m.x.data(), m.y.data(), m.z.data()), "writing the coordinates");
    const std::vector<std::string> coordNames = {"x", "y", "z"};
    auto p = charPointers(coordNames);
    check(ex_put_coord_names(id, p.data()), "writing the coordinate names");
    if (!m.nodeIds.empty()) {
      std::vector<int> ids(m.nodeIds.begin(), m.nodeIds.end());
      check(ex_put_id_map(id, EX_NODE_MAP, ids.data()), "writing the node id map");
    }
  }

  bool anyElementIds = false;
  for (const auto& b : m.blocks) anyElementIds = anyElementIds || !b.elementIds.empty();
  std::vector<int> elementIds;
  for (const auto& b : m.blocks) {
    const std::string where = "block " + std::to_string(b.id);
    const int nel = b.numElements();
    if (nel > 0) {
      std::vector<int> conn(b.connectivity.size());
      for (size_t k = 0; k < conn.size(); ++k) conn[k] = b.connectivity[k] + 1;
      check(ex_put_conn(id, EX_ELEM_BLOCK, b.id, conn.data(), nullptr, nullptr),
            "writing the connectivity of " + where);
      if (!b.attributeNames.empty())
        check(ex_put_attr(id, EX_ELEM_BLOCK, b.id, b.attributes.data()),
              "writing the attributes of " + where);
    }
    if (!b.attributeNames.empty()) {
      auto p = charPointers(b.attributeNames);
      check(ex_put_attr_names(id, EX_ELEM_BLOCK, b.id, p.data()),
            "writing the attribute names of " + where);
    }
    // A block without its own ids continues the numbering by position.
    for (int e = 0; e < nel; ++e)
      elementIds.push_back(b.elementIds.empty() ? int(elementIds.size()) + 1
                                                : int(b.elementIds[e]));
  }
  if (anyElementIds && ne > 0)
    check(ex_put_id_map(id, EX_ELEM_MAP, elementIds.data()), "writing the element id map");

  std::vector<std::string> names;
  for (const auto& b : m.blocks) names.push_back(b.name);
  if (nb > 0)
    check(ex_put_names(id, EX_ELEM_BLOCK, charPointers(names).data()), "writing the block names");

  names.clear();
  for (const auto& s : m.nodeSets) {
    names.push_back(s.name);
    if (s.nodes.empty()) continue;
    std::vector<int> nodes(s.nodes.size());
    for (size_t k = 0; k < nodes.size(); ++k) nodes[k] = s.nodes[k] + 1;
    check(ex_put_set(id, EX_NODE_SET, s.id, nodes.data(), nullptr),
          "writing node set " + std::to_string(s.id));
  }
  if (!names.empty())
    check(ex_put_names(id, EX_NODE_SET, charPointers(names).data()), "writing the node set names");

  names.clear();
  for (const auto& s : m.sideSets) {
    names.push_back(s.name);
    if (s.elements.empty()) continue;
    std::vector<int> elems(s.elements.size());
    for (size_t k = 0; k < elems.size(); ++k) elems[k] = s.elements[k] + 1;
    check(ex_put_set(id, EX_SIDE_SET, s.id, elems.data(), s.sides.data()),
          "writing side set " + std::to_string(s.id));
  }
  if (!names.empty())
    check(ex_put_names(id, EX_SIDE_SET, charPointers(names).data()), "writing the side set names");

  check(ex_update(id), "flushing the mesh (ex_update)");
  return closer.release();
}

MeshData readMeshOrInputError(const std::string& file) {
  try {
    return readMesh(file);
  } catch (const std::bad_alloc&) {
    // Sizes from a corrupt header can ask for more memory than there is.
    throw InputError("Exodus file '" + file +
                     "': out of memory reading it; the file is too "
                     "large or its header is corrupt");
  } catch (const std::length_error&) {
    throw InputError("Exodus file '" + file + "': implausible sizes; the file is corrupt");
  }
}

bool isHdf5(const std::string& file) {
  char magic[8] = {0};
  std::ifstream in(file, std::ios::binary);
  return in.read(magic, 8) && std::memcmp(magic, "\x89HDF\r\n\x1a\n", 8) == 0;
}

// Classic files are vetted before netCDF parses them, but netCDF-4 files are parsed by HDF5,
// which crashes on some corrupt files. Such a file is therefore read once in a child process
// first: a crash there becomes an InputError here, and any other error is passed on as is.
// The child only reads the file and leaves with _exit, so MPI and Kokkos in the parent are
// untouched. When no child can be started the file is simply read unguarded.
void readInChild(const std::string& file) {
  int fds[2];
  if (pipe(fds) != 0) return;
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return;
  }
  if (pid == 0) {
    close(fds[0]);
    // The parent reports the outcome; glibc's and HDF5's own crash messages would only confuse.
    const int devNull = open("/dev/null", O_WRONLY);
    if (devNull >= 0) dup2(devNull, STDERR_FILENO);
    int code = 0;
    try {
      readMeshOrInputError(file);
    } catch (const std::exception& e) {
      const std::string msg = e.what();
      const ssize_t written = write(fds[1], msg.data(), msg.size());  // best effort
      (void)written;
      code = 1;
    } catch (...) {
      code = 1;
    }
    _exit(code);
  }
  close(fds[1]);
  std::string msg;
  char buf[1024];
  for (;;) {
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n > 0) {
      msg.append(buf, size_t(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
  if (WIFEXITED(status) && !msg.empty()) throw InputError(msg);
  throw InputError("Exodus file '" + file + "': the netCDF-4 (HDF5) file is corrupt: reading it " +
                   (WIFSIGNALED(status) ? "crashed the HDF5 library (signal " +
                                              std::to_string(WTERMSIG(status)) + ")"
                                        : std::string("failed")));
}

}  // namespace

MeshData readExodus(const std::string& file) {
  if (isHdf5(file)) readInChild(file);
  return readMeshOrInputError(file);
}

namespace {

// The names of the file's variables of one kind ("nodal": EX_NODAL, "element": EX_ELEM_BLOCK).
std::vector<std::string> variableNames(Reader& r, int id, ex_entity_type type,
                                       const std::string& kind) {
  int numVars = 0;
  r.check(ex_get_variable_param(id, type, &numVars), "the " + kind + " variable count");
  if (numVars < 0 || numVars > 100000) r.fail("implausible " + kind + " variable count");
  std::vector<std::vector<char>> buffers(size_t(numVars), std::vector<char>(kNameBuffer, '\0'));
  std::vector<char*> ptrs;
  for (auto& b : buffers) ptrs.push_back(b.data());
  if (numVars > 0)
    r.check(ex_get_variable_names(id, type, numVars, ptrs.data()),
            "the " + kind + " variable names");
  std::vector<std::string> have;
  for (auto* p : ptrs) have.push_back(trimmed(p));
  return have;
}

// The 0-based index of variable `name` among `have`, and the step checked against the file's;
// failures name the closest name and list those there are, or the steps there are.
int variableIndex(Reader& r, const std::vector<std::string>& have, const std::string& name,
                  const std::string& kind, int step, int steps) {
  const auto it = std::find(have.begin(), have.end(), name);
  if (it == have.end()) {
    std::string msg = "has no " + kind + " variable '" + name + "'";
    const std::string close = closestMatch(name, have);
    if (!close.empty()) msg += ". Did you mean '" + close + "'?";
    std::string capital = kind;
    capital[0] = char(std::toupper((unsigned char)capital[0]));
    r.fail(msg + (have.empty() ? ". The file has no " + kind + " variables"
                               : ". " + capital + " variables: " + joinQuoted(have)));
  }
  if (step < 1 || step > steps)
    r.fail("time step " + std::to_string(step) + " of " + kind + " variable '" + name +
           "' does not exist: the file has " + std::to_string(steps) + " time step(s)" +
           (steps > 0 ? " (1.." + std::to_string(steps) + ")" : ""));
  return int(it - have.begin());
}

// Every value finite, else a failure naming the item ("node 3", "element 3 of element block 2").
void checkFinite(Reader& r, const std::vector<double>& v, const std::string& variable,
                 const std::string& item, const std::string& of, int step) {
  for (size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k]))
      r.fail(variable + " is not finite at " + item + " " + std::to_string(k + 1) + of +
             " (time step " + std::to_string(step) + ")");
}

}  // namespace

std::vector<std::vector<double>> readExodusNodalVariables(const std::string& file,
                                                          const std::vector<std::string>& names,
                                                          int step) {
  const int id = openForReading(file);
  FileCloser closer(id);
  Reader r(file, id);
  const int numNodes = r.count(ex_inquire_int(id, EX_INQ_NODES), "node count");
  const int steps = r.count(ex_inquire_int(id, EX_INQ_TIME), "time step count");
  const std::vector<std::string> have = variableNames(r, id, EX_NODAL, "nodal");
  std::vector<std::vector<double>> out;
  for (const auto& name : names) {
    const int k = variableIndex(r, have, name, "nodal", step, steps);
    std::vector<double> v(size_t(numNodes), 0.0);
    if (numNodes > 0)
      r.check(ex_get_var(id, step, EX_NODAL, k + 1, 1, numNodes, v.data()),
              "nodal variable '" + name + "' at time step " + std::to_string(step));
    checkFinite(r, v, "nodal variable '" + name + "'", "node", "", step);
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<std::vector<double>> readExodusElementVariables(const std::string& file, int blockId,
                                                            const std::vector<std::string>& names,
                                                            int step) {
  const int id = openForReading(file);
  FileCloser closer(id);
  Reader r(file, id);
  const std::string block = "element block " + std::to_string(blockId);
  const int steps = r.count(ex_inquire_int(id, EX_INQ_TIME), "time step count");
  const int numBlocks = r.count(ex_inquire_int(id, EX_INQ_ELEM_BLK), "element block count");
  std::vector<int64_t> ids(size_t(numBlocks), 0);
  if (numBlocks > 0) r.check(ex_get_ids(id, EX_ELEM_BLOCK, ids.data()), "the element block ids");
  if (std::find(ids.begin(), ids.end(), int64_t(blockId)) == ids.end()) r.fail("has no " + block);
  char type[kNameBuffer] = {0};
  int64_t numElements = 0, perElement = 0, perEdge = 0, perFace = 0, numAttributes = 0;
  r.check(ex_get_block(id, EX_ELEM_BLOCK, blockId, type, &numElements, &perElement, &perEdge,
                       &perFace, &numAttributes),
          "the parameters of " + block);
  if (numElements < 0 || numElements > 2000000000) r.fail(block + ": implausible element count");
  const std::vector<std::string> have = variableNames(r, id, EX_ELEM_BLOCK, "element");
  std::vector<int> truth(have.size(), 1);
  if (!have.empty())
    r.check(ex_get_object_truth_vector(id, EX_ELEM_BLOCK, blockId, int(have.size()), truth.data()),
            "the truth table of " + block);
  std::vector<std::vector<double>> out;
  for (const auto& name : names) {
    const int k = variableIndex(r, have, name, "element", step, steps);
    if (!truth[size_t(k)])
      r.fail(block + " has no values of element variable '" + name + "' (its truth table)");
    std::vector<double> v(size_t(numElements), 0.0);
    if (numElements > 0)
      r.check(
          ex_get_var(id, step, EX_ELEM_BLOCK, k + 1, blockId, numElements, v.data()),
          "element variable '" + name + "' of " + block + " at time step " + std::to_string(step));
    checkFinite(r, v, "element variable '" + name + "'", "element", " of " + block, step);
    out.push_back(std::move(v));
  }
  return out;
}

void writeExodusMesh(const std::string& file, const MeshData& mesh) {
  const int id = createFile(file, mesh, nullptr, nullptr);
  if (ex_close(id) < 0) writeFail(file, "closing failed: " + libraryMessage());
}

ExodusWriter::ExodusWriter(const std::string& file, const MeshData& mesh,
                           const ExodusLayout& layout)
    : file_(file),
      numNodes_(mesh.numNodes()),
      numNodal_(layout.nodal.size()),
      numElement_(layout.element.size()),
      numGlobal_(layout.global.size()) {
  for (const auto& b : mesh.blocks) {
    blockIds_.push_back(b.id);
    blockElements_.push_back(b.numElements());
  }
  handle_ = createFile(file, mesh, &layout, &truth_);
}

ExodusWriter::ExodusWriter(const std::string& file, const MeshData& mesh,
                           const ExodusLayout& layout, double keepUpTo)
    : file_(file),
      numNodes_(mesh.numNodes()),
      numNodal_(layout.nodal.size()),
      numElement_(layout.element.size()),
      numGlobal_(layout.global.size()) {
  for (const auto& b : mesh.blocks) {
    blockIds_.push_back(b.id);
    blockElements_.push_back(b.numElements());
  }
  auto fail = [&](const std::string& what) {
    throw RunError("restart: the results '" + file + "' cannot be continued: " + what);
  };
  quietLibrary();
  int cpuWordSize = sizeof(double), ioWordSize = 0;
  float version = 0;
  const int old = ex_open(file.c_str(), EX_READ, &cpuWordSize, &ioWordSize, &version);
  if (old < 0) fail("cannot open it: " + libraryMessage());
  FileCloser closer(old);
  // The same mesh and layout, or the frames cannot be copied.
  ex_init_params p{};
  if (ex_get_init_ext(old, &p) < 0) fail("cannot read its header: " + libraryMessage());
  int nv[3] = {0, 0, 0};
  ex_get_variable_param(old, EX_NODAL, &nv[0]);
  ex_get_variable_param(old, EX_ELEM_BLOCK, &nv[1]);
  ex_get_variable_param(old, EX_GLOBAL, &nv[2]);
  if (p.num_nodes != mesh.numNodes() || p.num_elem_blk != int64_t(mesh.blocks.size()) ||
      p.num_elem != mesh.numElements() || nv[0] != int(numNodal_) || nv[1] != int(numElement_) ||
      nv[2] != int(numGlobal_))
    fail("it holds another mesh or other variables (" + std::to_string(p.num_nodes) + " nodes, " +
         std::to_string(p.num_elem) + " elements, " + std::to_string(nv[2]) +
         " global variables; this run has " + std::to_string(mesh.numNodes()) + ", " +
         std::to_string(mesh.numElements()) + ", " + std::to_string(numGlobal_) + ")");
  // A new file with the steps up to keepUpTo, then renamed over the old one.
  const std::string tmp = file + ".tmp";
  handle_ = createFile(tmp, mesh, &layout, &truth_);
  const int steps = ex_inquire_int(old, EX_INQ_TIME);
  std::vector<std::vector<double>> nodal(numNodal_, std::vector<double>(size_t(numNodes_)));
  std::vector<std::vector<std::vector<double>>> element(blockIds_.size());
  std::vector<double> global(numGlobal_);
  for (int s = 1; s <= steps; ++s) {
    double t = 0;
    if (ex_get_time(old, s, &t) < 0) fail("cannot read the time of step " + std::to_string(s));
    if (!(t <= keepUpTo)) break;
    for (size_t v = 0; v < numNodal_; ++v)
      if (ex_get_var(old, s, EX_NODAL, int(v + 1), 1, numNodes_, nodal[v].data()) < 0)
        fail("cannot read step " + std::to_string(s) + ": " + libraryMessage());
    for (size_t b = 0; b < blockIds_.size(); ++b) {
      element[b].assign(numElement_, {});
      for (size_t v = 0; v < numElement_; ++v) {
        if (!truth_[b][v]) continue;
        element[b][v].resize(size_t(blockElements_[b]));
        if (ex_get_var(old, s, EX_ELEM_BLOCK, int(v + 1), blockIds_[b], blockElements_[b],
                       element[b][v].data()) < 0)
          fail("cannot read step " + std::to_string(s) + ": " + libraryMessage());
      }
    }
    if (numGlobal_ > 0 && ex_get_var(old, s, EX_GLOBAL, 1, 0, int(numGlobal_), global.data()) < 0)
      fail("cannot read step " + std::to_string(s) + ": " + libraryMessage());
    writeStep(t, nodal, element, global);
  }
  // The open handle follows the renamed file.
  if (std::rename(tmp.c_str(), file.c_str()) != 0)
    fail("cannot replace it: " + std::string(std::strerror(errno)));
}

ExodusWriter::~ExodusWriter() {
  // Every step was flushed already; a failing close has nothing left to lose.
  if (handle_ >= 0) ex_close(handle_);
}

void ExodusWriter::writeStep(double time, const std::vector<std::vector<double>>& nodal,
                             const std::vector<std::vector<std::vector<double>>>& element,
                             const std::vector<double>& global) {
  const std::string step = "step " + std::to_string(steps_ + 1);
  auto bad = [&](const std::string& what) { writeFail(file_, step + ": " + what); };
  // Checked up front so that a wrong call leaves no half-written step behind.
  if (nodal.size() != numNodal_)
    bad(std::to_string(nodal.size()) + " nodal variables given, the layout has " +
        std::to_string(numNodal_));
  for (size_t v = 0; v < nodal.size(); ++v)
    if (int(nodal[v].size()) != numNodes_)
      bad("nodal variable " + std::to_string(v + 1) + " has " + std::to_string(nodal[v].size()) +
          " values for " + std::to_string(numNodes_) + " nodes");
  const size_t nb = blockIds_.size();
  if (numElement_ > 0 && element.size() != nb)
    bad(std::to_string(element.size()) + " blocks of element variables given, the mesh has " +
        std::to_string(nb));
  for (size_t b = 0; b < nb && numElement_ > 0; ++b) {
    if (element[b].size() != numElement_ && !(element[b].empty() && blockElements_[b] == 0))
      bad("block " + std::to_string(blockIds_[b]) + " has " + std::to_string(element[b].size()) +
          " element variables, the layout has " + std::to_string(numElement_));
    for (size_t v = 0; v < numElement_; ++v)
      if (truth_[b][v] && int(element[b][v].size()) != blockElements_[b])
        bad("block " + std::to_string(blockIds_[b]) + " element variable " + std::to_string(v + 1) +
            " has " + std::to_string(element[b][v].size()) + " values for " +
            std::to_string(blockElements_[b]) + " elements");
  }
  if (global.size() != numGlobal_)
    bad(std::to_string(global.size()) + " global variables given, the layout has " +
        std::to_string(numGlobal_));

  const int s = steps_ + 1;
  auto check = [&](int rc, const std::string& what) { writeCheck(rc, file_, step + ": " + what); };
  check(ex_put_time(handle_, s, &time), "writing the time");
  for (size_t v = 0; v < numNodal_; ++v)
    check(ex_put_var(handle_, s, EX_NODAL, int(v + 1), 1, numNodes_, nodal[v].data()),
          "writing nodal variable " + std::to_string(v + 1));
  for (size_t b = 0; b < nb; ++b)
    for (size_t v = 0; v < numElement_; ++v)
      if (truth_[b][v])
        check(ex_put_var(handle_, s, EX_ELEM_BLOCK, int(v + 1), blockIds_[b], blockElements_[b],
                         element[b][v].data()),
              "writing element variable " + std::to_string(v + 1) + " of block " +
                  std::to_string(blockIds_[b]));
  if (numGlobal_ > 0)
    check(ex_put_glob_vars(handle_, s, int(numGlobal_), global.data()),
          "writing the global variables");
  check(ex_update(handle_), "flushing (ex_update)");
  steps_ = s;
}

}  // namespace shrike
