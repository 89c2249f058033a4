// Reading Exodus meshes and variables (core/io/Exodus.hpp), with every problem of the file an
// InputError naming it.
#include <exodusII.h>
#include <netcdf.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <new>
#include <set>
#include <stdexcept>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/Error.hpp"
#include "core/io/Exodus.hpp"
#include "core/io/ExodusHeader.hpp"
#include "core/io/ExodusLibrary.hpp"

namespace shrike {

using namespace exodus;

namespace {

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

}  // namespace shrike
