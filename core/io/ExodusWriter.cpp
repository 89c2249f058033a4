// Writing Exodus meshes and results (core/io/Exodus.hpp): classic 64-bit-offset files with
// 8-byte reals and 32-bit integers; every failure a RunError naming the file.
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

#include "core/Error.hpp"
#include "core/io/Exodus.hpp"
#include "core/io/ExodusLibrary.hpp"

namespace shrike {

using namespace exodus;

namespace {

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

}  // namespace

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
