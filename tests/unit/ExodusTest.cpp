// Exodus II reading and writing. Files go to per-process paths, so the suite runs unchanged on
// any number of MPI ranks without talking to MPI.
#include "core/io/Exodus.hpp"

#include "core/Error.hpp"

#include <exodusII.h>
#include <netcdf.h>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

namespace shrike {
namespace {

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "shrike_exodus_" + std::to_string(::getpid()) + "_" + name;
}

// Removes the file when the test ends, pass or fail.
struct TempFile {
  explicit TempFile(const std::string& name) : path(tempPath(name)) { std::remove(path.c_str()); }
  ~TempFile() { std::remove(path.c_str()); }
  std::string path;
};

// Two hexes side by side, a shell on the +x face, two spheres; ids deliberately not 1..n.
MeshData sampleMesh() {
  MeshData m;
  m.title = "round trip sample";
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) {
        m.x.push_back(0.5 * i);
        m.y.push_back(0.25 * j);
        m.z.push_back(1.0 / 3.0 * k);
      }
  m.x.push_back(5.0), m.y.push_back(0.1), m.z.push_back(0.2);
  m.x.push_back(6.0), m.y.push_back(-0.1), m.z.push_back(1e-7);
  for (int n = 0; n < m.numNodes(); ++n) m.nodeIds.push_back(100 + 3 * n);
  auto node = [](int i, int j, int k) { return i + 3 * j + 6 * k; };

  MeshBlock hex;
  hex.id = 10;
  hex.name = "solid";
  hex.type = ElementType::Hex8;
  for (int e = 0; e < 2; ++e) {
    const int c[8] = {node(e, 0, 0), node(e + 1, 0, 0), node(e + 1, 1, 0), node(e, 1, 0),
                      node(e, 0, 1), node(e + 1, 0, 1), node(e + 1, 1, 1), node(e, 1, 1)};
    hex.connectivity.insert(hex.connectivity.end(), c, c + 8);
  }
  hex.elementIds = {7, 9};
  m.blocks.push_back(hex);

  MeshBlock shell;
  shell.id = 20;
  shell.name = "skin";
  shell.type = ElementType::Shell4;
  shell.connectivity = {node(2, 0, 0), node(2, 1, 0), node(2, 1, 1), node(2, 0, 1)};
  shell.attributeNames = {"thickness"};
  shell.attributes = {0.01};
  shell.elementIds = {20};
  m.blocks.push_back(shell);

  MeshBlock spheres;
  spheres.id = 30;
  spheres.name = "particles";
  spheres.type = ElementType::Sphere;
  spheres.connectivity = {12, 13};
  spheres.attributeNames = {"radius", "volume"};
  spheres.attributes = {0.5, 0.523598775598, 0.25, 0.0654498469498};
  spheres.elementIds = {31, 1000000};
  m.blocks.push_back(spheres);

  NodeSetData ns;
  ns.id = 3;
  ns.name = "fixed_x0";
  ns.nodes = {node(0, 0, 0), node(0, 1, 0), node(0, 0, 1), node(0, 1, 1)};
  m.nodeSets.push_back(ns);
  ns.id = 4;
  ns.name = "a_node_set_name_longer_than_thirty_two_characters";
  ns.nodes = {12};
  m.nodeSets.push_back(ns);

  SideSetData ss;
  ss.id = 7;
  ss.name = "pressure";
  ss.elements = {0, 1, 2};
  ss.sides = {5, 6, 1};
  m.sideSets.push_back(ss);
  return m;
}

void expectSameMesh(const MeshData& a, const MeshData& b) {
  EXPECT_EQ(a.title, b.title);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.nodeIds, b.nodeIds);
  ASSERT_EQ(a.blocks.size(), b.blocks.size());
  for (size_t i = 0; i < a.blocks.size(); ++i) {
    SCOPED_TRACE("block " + std::to_string(i));
    EXPECT_EQ(a.blocks[i].id, b.blocks[i].id);
    EXPECT_EQ(a.blocks[i].name, b.blocks[i].name);
    EXPECT_EQ(a.blocks[i].type, b.blocks[i].type);
    EXPECT_EQ(a.blocks[i].connectivity, b.blocks[i].connectivity);
    EXPECT_EQ(a.blocks[i].attributeNames, b.blocks[i].attributeNames);
    EXPECT_EQ(a.blocks[i].attributes, b.blocks[i].attributes);
    EXPECT_EQ(a.blocks[i].elementIds, b.blocks[i].elementIds);
  }
  ASSERT_EQ(a.nodeSets.size(), b.nodeSets.size());
  for (size_t i = 0; i < a.nodeSets.size(); ++i) {
    EXPECT_EQ(a.nodeSets[i].id, b.nodeSets[i].id);
    EXPECT_EQ(a.nodeSets[i].name, b.nodeSets[i].name);
    EXPECT_EQ(a.nodeSets[i].nodes, b.nodeSets[i].nodes);
  }
  ASSERT_EQ(a.sideSets.size(), b.sideSets.size());
  for (size_t i = 0; i < a.sideSets.size(); ++i) {
    EXPECT_EQ(a.sideSets[i].id, b.sideSets[i].id);
    EXPECT_EQ(a.sideSets[i].name, b.sideSets[i].name);
    EXPECT_EQ(a.sideSets[i].elements, b.sideSets[i].elements);
    EXPECT_EQ(a.sideSets[i].sides, b.sideSets[i].sides);
  }
}

// Runs `f`, which must throw E with every one of `parts` in its message.
template <class E>
void expectThrowWith(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception thrown";
  } catch (const E& e) {
    const std::string msg = e.what();
    for (const auto& p : parts)
      EXPECT_NE(msg.find(p), std::string::npos) << msg << "\n  lacks: " << p;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

std::vector<char> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeBytes(const std::string& path, const char* data, size_t n) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data, std::streamsize(n));
}

TEST(Exodus, RoundTrip) {
  TempFile f("roundtrip.e");
  const MeshData mesh = sampleMesh();
  writeExodusMesh(f.path, mesh);
  const MeshData back = readExodus(f.path);
  expectSameMesh(mesh, back);
  EXPECT_EQ(back.numElements(), 5);
}

TEST(Exodus, RoundTripWithoutIdMapsAndNames) {
  TempFile f("noids.e");
  MeshData mesh = sampleMesh();
  mesh.nodeIds.clear();
  for (auto& b : mesh.blocks) {
    b.elementIds.clear();
    b.name.clear();
  }
  mesh.nodeSets[0].name.clear();
  writeExodusMesh(f.path, mesh);
  const MeshData back = readExodus(f.path);
  // Absent maps read back as 1..n and absent names as the documented defaults.
  ASSERT_EQ(back.numNodes(), mesh.numNodes());
  for (int n = 0; n < back.numNodes(); ++n) EXPECT_EQ(back.nodeIds[n], n + 1);
  EXPECT_EQ(back.blocks[2].elementIds, (std::vector<long long>{4, 5}));
  EXPECT_EQ(back.blocks[0].name, "block_10");
  EXPECT_EQ(back.blocks[2].name, "block_30");
  EXPECT_EQ(back.nodeSets[0].name, "nodeset_3");
}

TEST(Exodus, EmptyBlocksAndSets) {
  TempFile f("empty_parts.e"), r("empty_parts_results.e");
  MeshData mesh = sampleMesh();
  MeshBlock empty;
  empty.id = 15;
  empty.name = "nothing_yet";
  mesh.blocks.insert(mesh.blocks.begin() + 1, empty);
  NodeSetData ns;
  ns.id = 9;
  ns.name = "no_nodes";
  mesh.nodeSets.push_back(ns);
  SideSetData ss;
  ss.id = 8;
  ss.name = "no_sides";
  mesh.sideSets.insert(mesh.sideSets.begin(), ss);
  writeExodusMesh(f.path, mesh);
  expectSameMesh(mesh, readExodus(f.path));

  ExodusLayout layout;
  layout.element = {"EQPS"};
  {
    ExodusWriter w(r.path, mesh, layout);
    std::vector<std::vector<std::vector<double>>> e;
    for (const auto& b : mesh.blocks) e.push_back({std::vector<double>(b.numElements(), 0.5)});
    w.writeStep(0.0, {}, e, {});
    e[1].clear();  // the empty block may also pass no variables at all
    w.writeStep(1.0, {}, e, {});
    EXPECT_EQ(w.stepsWritten(), 2);
  }
  expectSameMesh(mesh, readExodus(r.path));
}

// --- A file written with plain netCDF, laid out the way Exodus 6.02 lays out its files, so that
// the reader is tested against the format and not only against our own writer.

struct Nc {
  explicit Nc(const std::string& path) {
    ok(nc_create(path.c_str(), NC_CLOBBER | NC_64BIT_OFFSET, &id), "nc_create");
  }
  ~Nc() {
    if (id >= 0) nc_close(id);
  }
  void ok(int rc, const std::string& what) {
    ASSERT_EQ(rc, NC_NOERR) << what << ": " << nc_strerror(rc);
  }
  int dim(const char* name, size_t len) {
    int d = -1;
    ok(nc_def_dim(id, name, len, &d), name);
    return d;
  }
  int var(const char* name, nc_type type, std::vector<int> dims) {
    int v = -1;
    ok(nc_def_var(id, name, type, int(dims.size()), dims.data(), &v), name);
    return v;
  }
  void text(int var, const char* att, const std::string& value) {
    ok(nc_put_att_text(id, var, att, value.size(), value.c_str()), att);
  }
  int id = -1;
};

// Puts fixed-width, zero-padded strings into a [count][width] char variable.
void putStrings(Nc& nc, int var, const std::vector<std::string>& s, size_t width) {
  std::vector<char> buf(s.size() * width, '\0');
  for (size_t i = 0; i < s.size(); ++i) std::memcpy(&buf[i * width], s[i].data(), s[i].size());
  nc.ok(nc_put_var_text(nc.id, var, buf.data()), "strings");
}

// 12 nodes: a HEX8 (nodes 1-8), a SHELL4 on its top (5-8), two SPHEREs (nodes 9, 10); nodes 11
// and 12 are unused. Node set 40 {1,2,3,4}, side set 50 {hex side 5, shell side 1}.
void writeForeignFile(const std::string& path, bool withNames, size_t nameLen = 33,
                      const std::string& longName = "") {
  Nc nc(path);
  const int dString = nc.dim("len_string", 33);
  (void)dString;
  const int dLine = nc.dim("len_line", 81);
  (void)dLine;
  nc.dim("four", 4);
  const int dName = nc.dim("len_name", nameLen);
  const int dTime = nc.dim("time_step", NC_UNLIMITED);
  const int dDim = nc.dim("num_dim", 3);
  const int dNodes = nc.dim("num_nodes", 12);
  const int dElem = nc.dim("num_elem", 4);
  const int dBlk = nc.dim("num_el_blk", 3);
  const int dNs = nc.dim("num_node_sets", 1);
  const int dSs = nc.dim("num_side_sets", 1);
  const int dEl1 = nc.dim("num_el_in_blk1", 1);
  const int dNpe1 = nc.dim("num_nod_per_el1", 8);
  const int dEl2 = nc.dim("num_el_in_blk2", 1);
  const int dNpe2 = nc.dim("num_nod_per_el2", 4);
  const int dEl3 = nc.dim("num_el_in_blk3", 2);
  const int dNpe3 = nc.dim("num_nod_per_el3", 1);
  const int dAtt3 = nc.dim("num_att_in_blk3", 2);
  const int dNodNs1 = nc.dim("num_nod_ns1", 4);
  const int dSideSs1 = nc.dim("num_side_ss1", 2);

  const float version = 6.02f;
  const int wordSize = 8, fileSize = 1, maxName = 32;
  nc.ok(nc_put_att_float(nc.id, NC_GLOBAL, "api_version", NC_FLOAT, 1, &version), "api_version");
  nc.ok(nc_put_att_float(nc.id, NC_GLOBAL, "version", NC_FLOAT, 1, &version), "version");
  nc.ok(nc_put_att_int(nc.id, NC_GLOBAL, "floating_point_word_size", NC_INT, 1, &wordSize), "ws");
  nc.ok(nc_put_att_int(nc.id, NC_GLOBAL, "file_size", NC_INT, 1, &fileSize), "file_size");
  nc.ok(nc_put_att_int(nc.id, NC_GLOBAL, "maximum_name_length", NC_INT, 1, &maxName), "maxname");
  nc.text(NC_GLOBAL, "title", "foreign file");

  nc.var("time_whole", NC_DOUBLE, {dTime});
  const int ebStatus = nc.var("eb_status", NC_INT, {dBlk});
  const int ebProp = nc.var("eb_prop1", NC_INT, {dBlk});
  nc.text(ebProp, "name", "ID");
  const int nsStatus = nc.var("ns_status", NC_INT, {dNs});
  const int nsProp = nc.var("ns_prop1", NC_INT, {dNs});
  nc.text(nsProp, "name", "ID");
  const int ssStatus = nc.var("ss_status", NC_INT, {dSs});
  const int ssProp = nc.var("ss_prop1", NC_INT, {dSs});
  nc.text(ssProp, "name", "ID");
  const int cx = nc.var("coordx", NC_DOUBLE, {dNodes});
  const int cy = nc.var("coordy", NC_DOUBLE, {dNodes});
  const int cz = nc.var("coordz", NC_DOUBLE, {dNodes});
  int ebNames = -1, nsNames = -1, ssNames = -1;
  if (withNames) {
    ebNames = nc.var("eb_names", NC_CHAR, {dBlk, dName});
    nsNames = nc.var("ns_names", NC_CHAR, {dNs, dName});
    ssNames = nc.var("ss_names", NC_CHAR, {dSs, dName});
  }
  const int coorNames = nc.var("coor_names", NC_CHAR, {dDim, dName});
  const int nodeMap = nc.var("node_num_map", NC_INT, {dNodes});
  const int elemMap = nc.var("elem_num_map", NC_INT, {dElem});
  const int conn1 = nc.var("connect1", NC_INT, {dEl1, dNpe1});
  nc.text(conn1, "elem_type", "HEX8");
  const int conn2 = nc.var("connect2", NC_INT, {dEl2, dNpe2});
  nc.text(conn2, "elem_type", "SHELL4");
  const int attr3 = nc.var("attrib3", NC_DOUBLE, {dEl3, dAtt3});
  const int attrName3 = nc.var("attrib_name3", NC_CHAR, {dAtt3, dName});
  const int conn3 = nc.var("connect3", NC_INT, {dEl3, dNpe3});
  nc.text(conn3, "elem_type", "SPHERE");
  const int nodeNs = nc.var("node_ns1", NC_INT, {dNodNs1});
  const int elemSs = nc.var("elem_ss1", NC_INT, {dSideSs1});
  const int sideSs = nc.var("side_ss1", NC_INT, {dSideSs1});
  nc.ok(nc_enddef(nc.id), "enddef");

  const int ones[3] = {1, 1, 1};
  const int blockIds[3] = {11, 22, 33};
  nc.ok(nc_put_var_int(nc.id, ebStatus, ones), "eb_status");
  nc.ok(nc_put_var_int(nc.id, ebProp, blockIds), "eb_prop1");
  const int nsId = 40, ssId = 50;
  nc.ok(nc_put_var_int(nc.id, nsStatus, ones), "ns_status");
  nc.ok(nc_put_var_int(nc.id, nsProp, &nsId), "ns_prop1");
  nc.ok(nc_put_var_int(nc.id, ssStatus, ones), "ss_status");
  nc.ok(nc_put_var_int(nc.id, ssProp, &ssId), "ss_prop1");
  std::vector<double> x(12), y(12), z(12);
  for (int n = 0; n < 12; ++n) {
    x[n] = n + 0.5;
    y[n] = -2.0 * n;
    z[n] = 0.125 * n * n;
  }
  nc.ok(nc_put_var_double(nc.id, cx, x.data()), "coordx");
  nc.ok(nc_put_var_double(nc.id, cy, y.data()), "coordy");
  nc.ok(nc_put_var_double(nc.id, cz, z.data()), "coordz");
  if (withNames) {
    putStrings(nc, ebNames, {"brick", "plate", longName.empty() ? "balls" : longName}, nameLen);
    putStrings(nc, nsNames, {"bottom"}, nameLen);
    putStrings(nc, ssNames, {"top_load"}, nameLen);
  }
  putStrings(nc, coorNames, {"x", "y", "z"}, nameLen);
  std::vector<int> nodeIds(12), elemIds = {501, 502, 503, 504};
  for (int n = 0; n < 12; ++n) nodeIds[n] = 1000 + n;
  nc.ok(nc_put_var_int(nc.id, nodeMap, nodeIds.data()), "node_num_map");
  nc.ok(nc_put_var_int(nc.id, elemMap, elemIds.data()), "elem_num_map");
  const int c1[8] = {1, 2, 3, 4, 5, 6, 7, 8}, c2[4] = {5, 6, 7, 8}, c3[2] = {9, 10};
  nc.ok(nc_put_var_int(nc.id, conn1, c1), "connect1");
  nc.ok(nc_put_var_int(nc.id, conn2, c2), "connect2");
  nc.ok(nc_put_var_int(nc.id, conn3, c3), "connect3");
  const double a3[4] = {0.1, 0.2, 0.3, 0.4};  // element-major: (r1, v1), (r2, v2)
  nc.ok(nc_put_var_double(nc.id, attr3, a3), "attrib3");
  putStrings(nc, attrName3, {"radius", longName.empty() ? "volume" : longName}, nameLen);
  const int ns[4] = {1, 2, 3, 4}, ssE[2] = {1, 2}, ssS[2] = {5, 1};
  nc.ok(nc_put_var_int(nc.id, nodeNs, ns), "node_ns1");
  nc.ok(nc_put_var_int(nc.id, elemSs, ssE), "elem_ss1");
  nc.ok(nc_put_var_int(nc.id, sideSs, ssS), "side_ss1");
}

TEST(Exodus, ForeignFile) {
  TempFile f("foreign.e");
  ASSERT_NO_FATAL_FAILURE(writeForeignFile(f.path, true));
  const MeshData m = readExodus(f.path);
  EXPECT_EQ(m.title, "foreign file");
  ASSERT_EQ(m.numNodes(), 12);
  for (int n = 0; n < 12; ++n) {
    EXPECT_EQ(m.x[n], n + 0.5);
    EXPECT_EQ(m.y[n], -2.0 * n);
    EXPECT_EQ(m.z[n], 0.125 * n * n);
    EXPECT_EQ(m.nodeIds[n], 1000 + n);
  }
  ASSERT_EQ(m.blocks.size(), 3u);
  EXPECT_EQ(m.blocks[0].id, 11);
  EXPECT_EQ(m.blocks[0].name, "brick");
  EXPECT_EQ(m.blocks[0].type, ElementType::Hex8);
  EXPECT_EQ(m.blocks[0].connectivity, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_TRUE(m.blocks[0].attributeNames.empty());
  EXPECT_EQ(m.blocks[0].elementIds, (std::vector<long long>{501}));
  EXPECT_EQ(m.blocks[1].id, 22);
  EXPECT_EQ(m.blocks[1].name, "plate");
  EXPECT_EQ(m.blocks[1].type, ElementType::Shell4);
  EXPECT_EQ(m.blocks[1].connectivity, (std::vector<int>{4, 5, 6, 7}));
  EXPECT_EQ(m.blocks[1].elementIds, (std::vector<long long>{502}));
  EXPECT_EQ(m.blocks[2].id, 33);
  EXPECT_EQ(m.blocks[2].name, "balls");
  EXPECT_EQ(m.blocks[2].type, ElementType::Sphere);
  EXPECT_EQ(m.blocks[2].connectivity, (std::vector<int>{8, 9}));
  EXPECT_EQ(m.blocks[2].attributeNames, (std::vector<std::string>{"radius", "volume"}));
  EXPECT_EQ(m.blocks[2].attributes, (std::vector<double>{0.1, 0.2, 0.3, 0.4}));
  EXPECT_EQ(m.blocks[2].elementIds, (std::vector<long long>{503, 504}));
  ASSERT_EQ(m.nodeSets.size(), 1u);
  EXPECT_EQ(m.nodeSets[0].id, 40);
  EXPECT_EQ(m.nodeSets[0].name, "bottom");
  EXPECT_EQ(m.nodeSets[0].nodes, (std::vector<int>{0, 1, 2, 3}));
  ASSERT_EQ(m.sideSets.size(), 1u);
  EXPECT_EQ(m.sideSets[0].id, 50);
  EXPECT_EQ(m.sideSets[0].name, "top_load");
  EXPECT_EQ(m.sideSets[0].elements, (std::vector<int>{0, 1}));
  EXPECT_EQ(m.sideSets[0].sides, (std::vector<int>{5, 1}));
}

TEST(Exodus, ForeignFileWithoutNames) {
  TempFile f("foreign_nonames.e");
  ASSERT_NO_FATAL_FAILURE(writeForeignFile(f.path, false));
  const MeshData m = readExodus(f.path);
  ASSERT_EQ(m.blocks.size(), 3u);
  EXPECT_EQ(m.blocks[0].name, "block_11");
  EXPECT_EQ(m.blocks[1].name, "block_22");
  EXPECT_EQ(m.blocks[2].name, "block_33");
  EXPECT_EQ(m.nodeSets[0].name, "nodeset_40");
  EXPECT_EQ(m.sideSets[0].name, "sideset_50");
  EXPECT_EQ(m.blocks[2].attributes, (std::vector<double>{0.1, 0.2, 0.3, 0.4}));
}

struct RawBlock {
  std::string type;
  int nodesPerElement;
  std::vector<int> connectivity;  // 1-based, as Exodus stores it
};

// Writes a small file through the Exodus API with block ids 1, 2, ... and whatever types.
void writeWithTypes(const std::string& path, int numDim, const std::vector<RawBlock>& blocks,
                    int numNodes) {
  int cpu = 8, io = 8;
  const int id = ex_create(path.c_str(), EX_CLOBBER, &cpu, &io);
  ASSERT_GE(id, 0);
  size_t ne = 0;
  for (const auto& b : blocks) ne += b.connectivity.size() / b.nodesPerElement;
  ASSERT_EQ(ex_put_init(id, "types", numDim, numNodes, int64_t(ne), int64_t(blocks.size()), 0, 0),
            0);
  std::vector<double> x(numNodes), y(numNodes), z(numNodes);
  for (int n = 0; n < numNodes; ++n) x[n] = n, y[n] = 2 * n, z[n] = 3 * n;
  ASSERT_EQ(ex_put_coord(id, x.data(), y.data(), z.data()), 0);
  for (size_t b = 0; b < blocks.size(); ++b) {
    const int npe = blocks[b].nodesPerElement;
    const int nel = int(blocks[b].connectivity.size()) / npe;
    ASSERT_EQ(
        ex_put_block(id, EX_ELEM_BLOCK, int64_t(b + 1), blocks[b].type.c_str(), nel, npe, 0, 0, 0),
        0);
  }
  for (size_t b = 0; b < blocks.size(); ++b)
    ASSERT_EQ(ex_put_conn(id, EX_ELEM_BLOCK, int64_t(b + 1), blocks[b].connectivity.data(), nullptr,
                          nullptr),
              0);
  ex_close(id);
}

TEST(Exodus, ElementTypeNamesAreCaseInsensitive) {
  TempFile f("types.e");
  ASSERT_NO_FATAL_FAILURE(writeWithTypes(f.path, 3,
                                         {{"hex", 8, {1, 2, 3, 4, 5, 6, 7, 8}},
                                          {"Hex8", 8, {1, 2, 3, 4, 5, 6, 7, 8}},
                                          {"shell", 4, {1, 2, 3, 4}},
                                          {"QUAD4", 4, {1, 2, 3, 4}},
                                          {"Shell4", 4, {1, 2, 3, 4}},
                                          {"sphere", 1, {8}}},
                                         8));
  const MeshData m = readExodus(f.path);
  ASSERT_EQ(m.blocks.size(), 6u);
  EXPECT_EQ(m.blocks[0].type, ElementType::Hex8);
  EXPECT_EQ(m.blocks[1].type, ElementType::Hex8);
  EXPECT_EQ(m.blocks[2].type, ElementType::Shell4);
  EXPECT_EQ(m.blocks[3].type, ElementType::Shell4);
  EXPECT_EQ(m.blocks[4].type, ElementType::Shell4);
  EXPECT_EQ(m.blocks[5].type, ElementType::Sphere);
  EXPECT_EQ(m.blocks[5].connectivity, (std::vector<int>{7}));
}

// A 2-D file (num_dim 2) is refused as 2-D (issue 19 §2), not read with z = 0.
TEST(Exodus, TwoDimensionalFileIsRefused) {
  TempFile f("twod.e");
  ASSERT_NO_FATAL_FAILURE(writeWithTypes(f.path, 2, {{"QUAD4", 4, {1, 2, 3, 4}}}, 4));
  expectThrowWith<InputError>(
      [&] { readExodus(f.path); },
      {"twod.e", "is a 2-D mesh (num_dim = 2): Shrike reads 3-D meshes only"});
}

TEST(Exodus, MissingFile) {
  const std::string path = tempPath("does_not_exist.e");
  expectThrowWith<InputError>([&] { readExodus(path); }, {path});
}

TEST(Exodus, TextFileIsNotExodus) {
  TempFile f("text.e");
  const std::string text = "this is not an Exodus file\njust some text\n";
  writeBytes(f.path, text.data(), text.size());
  expectThrowWith<InputError>([&] { readExodus(f.path); }, {f.path});
}

TEST(Exodus, NetcdfFileThatIsNotExodus) {
  TempFile f("plain.nc");
  {
    Nc nc(f.path);
    nc.dim("whatever", 3);
  }
  expectThrowWith<InputError>([&] { readExodus(f.path); }, {f.path});
}

TEST(Exodus, TruncatedFile) {
  TempFile good("good.e"), half("half.e"), almost("almost.e");
  writeExodusMesh(good.path, sampleMesh());
  const std::vector<char> bytes = readBytes(good.path);
  ASSERT_GT(bytes.size(), 100u);
  writeBytes(half.path, bytes.data(), bytes.size() / 2);
  expectThrowWith<InputError>([&] { readExodus(half.path); }, {half.path});
  // Cut inside the data, where netCDF itself would read zeros instead of failing.
  writeBytes(almost.path, bytes.data(), bytes.size() - 4);
  expectThrowWith<InputError>([&] { readExodus(almost.path); }, {almost.path, "truncated"});
}

TEST(Exodus, EmptyFile) {
  TempFile f("empty.e");
  writeBytes(f.path, "", 0);
  expectThrowWith<InputError>([&] { readExodus(f.path); }, {f.path});
}

TEST(Exodus, UnsupportedElementType) {
  TempFile f("tetra.e");
  ASSERT_NO_FATAL_FAILURE(writeWithTypes(
      f.path, 3, {{"HEX8", 8, {1, 2, 3, 4, 5, 6, 7, 8}}, {"TETRA4", 4, {1, 2, 3, 4}}}, 8));
  expectThrowWith<InputError>([&] { readExodus(f.path); },
                              {f.path, "block 2", "block_2", "TETRA4", "HEX8", "SHELL4", "SPHERE"});
}

TEST(Exodus, ConnectivityOutOfRange) {
  TempFile f("badconn.e");
  ASSERT_NO_FATAL_FAILURE(writeWithTypes(f.path, 3, {{"HEX8", 8, {1, 2, 3, 4, 5, 6, 7, 99}}}, 8));
  expectThrowWith<InputError>([&] { readExodus(f.path); }, {f.path, "block 1", "connectivity"});
}

TEST(Exodus, CorruptBytesNeverCrash) {
  // Overwrites spans of a valid file with garbage; every result must be a mesh or an InputError.
  TempFile good("fuzz_src.e"), bad("fuzz.e");
  writeExodusMesh(good.path, sampleMesh());
  const std::vector<char> bytes = readBytes(good.path);
  unsigned seed = 12345;
  auto next = [&] { return seed = seed * 1103515245u + 12345u, (seed >> 8) & 0xffffff; };
  int rejected = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<char> copy = bytes;
    const size_t at = next() % copy.size();
    const size_t len = 1 + next() % 8;
    for (size_t k = at; k < std::min(copy.size(), at + len); ++k) copy[k] = char(next());
    writeBytes(bad.path, copy.data(), copy.size());
    try {
      readExodus(bad.path);
    } catch (const InputError& e) {
      ++rejected;
      EXPECT_NE(std::string(e.what()).find(bad.path), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(rejected, 0);
}

// Attributes Exodus 6.02 would copy into fixed-size fields, overrunning them.
TEST(Exodus, OversizedAttributesAreRejected) {
  TempFile good("attr_src.e"), bad("attr.e");
  writeExodusMesh(good.path, sampleMesh());
  const std::vector<char> bytes = readBytes(good.path);
  auto edit = [&](const std::function<void(int)>& change) {
    writeBytes(bad.path, bytes.data(), bytes.size());
    int nc = -1;
    ASSERT_EQ(nc_open(bad.path.c_str(), NC_WRITE, &nc), NC_NOERR);
    ASSERT_EQ(nc_redef(nc), NC_NOERR);
    change(nc);
    ASSERT_EQ(nc_close(nc), NC_NOERR);
  };
  const std::vector<int> many(100, 8);
  ASSERT_NO_FATAL_FAILURE(edit([&](int nc) {
    nc_put_att_int(nc, NC_GLOBAL, "file_size", NC_INT, many.size(), many.data());
  }));
  expectThrowWith<InputError>([&] { readExodus(bad.path); }, {bad.path, "file_size"});
  ASSERT_NO_FATAL_FAILURE(edit([&](int nc) {
    int var = -1;
    nc_inq_varid(nc, "connect1", &var);
    const std::string type(500, 'H');
    nc_put_att_text(nc, var, "elem_type", type.size(), type.c_str());
  }));
  expectThrowWith<InputError>([&] { readExodus(bad.path); }, {bad.path, "connect1"});
  // A long title is merely cut to Exodus' 80 characters.
  ASSERT_NO_FATAL_FAILURE(edit([&](int nc) {
    const std::string title(300, 'T');
    nc_put_att_text(nc, NC_GLOBAL, "title", title.size(), title.c_str());
  }));
  EXPECT_EQ(readExodus(bad.path).title, std::string(80, 'T'));
}

// netCDF-4 files go through HDF5, which is read in a child process first because it can crash
// on corrupt input; a valid one must read as usual and a damaged one give an InputError.
TEST(Exodus, NetCdf4Files) {
  TempFile good("nc4.e"), bad("nc4_bad.e");
  {
    int cpu = 8, io = 8;
    const int id = ex_create(good.path.c_str(), EX_CLOBBER | EX_NETCDF4, &cpu, &io);
    ASSERT_GE(id, 0);
    ASSERT_EQ(ex_put_init(id, "netcdf4", 3, 8, 1, 1, 0, 0), 0);
    const double x[8] = {0, 1, 1, 0, 0, 1, 1, 0}, y[8] = {0, 0, 1, 1, 0, 0, 1, 1},
                 z[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    ASSERT_EQ(ex_put_coord(id, x, y, z), 0);
    ASSERT_EQ(ex_put_block(id, EX_ELEM_BLOCK, 5, "HEX8", 1, 8, 0, 0, 0), 0);
    const int conn[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    ASSERT_EQ(ex_put_conn(id, EX_ELEM_BLOCK, 5, conn, nullptr, nullptr), 0);
    ex_close(id);
  }
  const MeshData m = readExodus(good.path);
  EXPECT_EQ(m.title, "netcdf4");
  ASSERT_EQ(m.blocks.size(), 1u);
  EXPECT_EQ(m.blocks[0].connectivity, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(m.z[7], 1.0);

  const std::vector<char> bytes = readBytes(good.path);
  writeBytes(bad.path, bytes.data(), bytes.size() / 2);
  expectThrowWith<InputError>([&] { readExodus(bad.path); }, {bad.path});
  unsigned seed = 777;
  auto next = [&] { return seed = seed * 1103515245u + 12345u, (seed >> 8) & 0xffffff; };
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<char> copy = bytes;
    for (int k = 0; k < 3; ++k) copy[next() % copy.size()] = char(next());
    writeBytes(bad.path, copy.data(), copy.size());
    try {
      readExodus(bad.path);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad.path), std::string::npos) << e.what();
    }
  }
}

// --- Results

struct ResultsCase {
  MeshData mesh = sampleMesh();
  ExodusLayout layout;
  ResultsCase() {
    layout.nodal = {"DISPLX", "DISPLY", "DISPLZ"};
    layout.element = {"STRESS", "EQPS"};
    layout.truth = {{1, 1}, {1, 0}, {0, 0}};  // hex: both, shell: STRESS, spheres: none
    layout.global = {"KINETIC_ENERGY", "DT"};
  }
  static double nodal(int step, int var, int node) { return step * 100.0 + var * 10.0 + node; }
  static double elem(int step, int block, int var, int e) {
    return -(step * 1000.0 + block * 100.0 + var * 10.0 + e);
  }
  void write(ExodusWriter& w, int step) const {
    std::vector<std::vector<double>> n(3, std::vector<double>(mesh.numNodes()));
    for (int v = 0; v < 3; ++v)
      for (int i = 0; i < mesh.numNodes(); ++i) n[v][i] = nodal(step, v, i);
    std::vector<std::vector<std::vector<double>>> e(3, std::vector<std::vector<double>>(2));
    for (int b = 0; b < 3; ++b)
      for (int v = 0; v < 2; ++v)
        if (layout.truth[b][v])
          for (int i = 0; i < mesh.blocks[b].numElements(); ++i)
            e[b][v].push_back(elem(step, b, v, i));
    w.writeStep(0.5 * step, n, e, {step * 2.0, 1e-3 * step});
  }
};

std::vector<std::string> variableNames(int id, ex_entity_type type) {
  int n = 0;
  EXPECT_EQ(ex_get_variable_param(id, type, &n), 0);
  std::vector<std::vector<char>> buf(n, std::vector<char>(MAX_NAME_LENGTH + 1, '\0'));
  std::vector<char*> p;
  for (auto& b : buf) p.push_back(b.data());
  if (n > 0) {
    EXPECT_EQ(ex_get_variable_names(id, type, n, p.data()), 0);
  }
  std::vector<std::string> names;
  for (auto& b : buf) names.push_back(b.data());
  return names;
}

TEST(Exodus, WriterThreeSteps) {
  TempFile f("results.e");
  ResultsCase rc;
  {
    ExodusWriter w(f.path, rc.mesh, rc.layout);
    EXPECT_EQ(w.file(), f.path);
    EXPECT_EQ(w.stepsWritten(), 0);
    for (int s = 1; s <= 3; ++s) rc.write(w, s);
    EXPECT_EQ(w.stepsWritten(), 3);
  }
  expectSameMesh(rc.mesh, readExodus(f.path));

  int cpu = 8, io = 0;
  float version = 0;
  const int id = ex_open(f.path.c_str(), EX_READ, &cpu, &io, &version);
  ASSERT_GE(id, 0);
  EXPECT_EQ(ex_inquire_int(id, EX_INQ_TIME), 3);
  EXPECT_EQ(variableNames(id, EX_NODAL), rc.layout.nodal);
  EXPECT_EQ(variableNames(id, EX_ELEM_BLOCK), rc.layout.element);
  EXPECT_EQ(variableNames(id, EX_GLOBAL), rc.layout.global);
  std::vector<int> truth(6, -1);
  EXPECT_EQ(ex_get_truth_table(id, EX_ELEM_BLOCK, 3, 2, truth.data()), 0);
  EXPECT_EQ(truth, (std::vector<int>{1, 1, 1, 0, 0, 0}));
  const int nn = rc.mesh.numNodes();
  for (int s = 1; s <= 3; ++s) {
    SCOPED_TRACE("step " + std::to_string(s));
    double t = -1;
    EXPECT_EQ(ex_get_time(id, s, &t), 0);
    EXPECT_EQ(t, 0.5 * s);
    for (int v = 0; v < 3; ++v) {
      std::vector<double> vals(nn, -1);
      EXPECT_EQ(ex_get_var(id, s, EX_NODAL, v + 1, 1, nn, vals.data()), 0);
      for (int i = 0; i < nn; ++i) EXPECT_EQ(vals[i], ResultsCase::nodal(s, v, i));
    }
    for (int b = 0; b < 3; ++b)
      for (int v = 0; v < 2; ++v) {
        if (!rc.layout.truth[b][v]) continue;
        const int nel = rc.mesh.blocks[b].numElements();
        std::vector<double> vals(nel, 1);
        EXPECT_EQ(ex_get_var(id, s, EX_ELEM_BLOCK, v + 1, rc.mesh.blocks[b].id, nel, vals.data()),
                  0);
        for (int i = 0; i < nel; ++i) EXPECT_EQ(vals[i], ResultsCase::elem(s, b, v, i));
      }
    std::vector<double> g(2, -1);
    EXPECT_EQ(ex_get_var(id, s, EX_GLOBAL, 1, 0, 2, g.data()), 0);
    EXPECT_EQ(g, (std::vector<double>{s * 2.0, 1e-3 * s}));
  }
  ex_close(id);
}

TEST(Exodus, WriterStepsAreOnDiskBeforeClose) {
  // ex_update after each step: another reader sees the steps while the writer is still open,
  // which is what survives a crash.
  TempFile f("flushed.e");
  ResultsCase rc;
  ExodusWriter w(f.path, rc.mesh, rc.layout);
  rc.write(w, 1);
  rc.write(w, 2);
  int cpu = 8, io = 0;
  float version = 0;
  const int id = ex_open(f.path.c_str(), EX_READ, &cpu, &io, &version);
  ASSERT_GE(id, 0);
  EXPECT_EQ(ex_inquire_int(id, EX_INQ_TIME), 2);
  double t = -1;
  EXPECT_EQ(ex_get_time(id, 2, &t), 0);
  EXPECT_EQ(t, 1.0);
  ex_close(id);
}

TEST(Exodus, WriterWithoutElementVariables) {
  TempFile f("nodal_only.e");
  MeshData mesh = sampleMesh();
  ExodusLayout layout;
  layout.nodal = {"VELX"};
  {
    ExodusWriter w(f.path, mesh, layout);
    w.writeStep(0.0, {std::vector<double>(mesh.numNodes(), 1.5)}, {}, {});
    w.writeStep(1.0, {std::vector<double>(mesh.numNodes(), 2.5)}, {}, {});
    EXPECT_EQ(w.stepsWritten(), 2);
  }
  int cpu = 8, io = 0;
  float version = 0;
  const int id = ex_open(f.path.c_str(), EX_READ, &cpu, &io, &version);
  ASSERT_GE(id, 0);
  std::vector<double> v(mesh.numNodes());
  EXPECT_EQ(ex_get_var(id, 2, EX_NODAL, 1, 1, mesh.numNodes(), v.data()), 0);
  EXPECT_EQ(v, std::vector<double>(mesh.numNodes(), 2.5));
  ex_close(id);
}

TEST(Exodus, WriterIntoMissingDirectory) {
  const std::string path = tempPath("no_such_dir") + "/results.e";
  ResultsCase rc;
  expectThrowWith<RunError>([&] { ExodusWriter w(path, rc.mesh, rc.layout); }, {path});
  expectThrowWith<RunError>([&] { writeExodusMesh(path, rc.mesh); }, {path});
}

TEST(Exodus, WriterRejectsWrongSizes) {
  TempFile f("wrong_sizes.e");
  ResultsCase rc;
  ExodusWriter w(f.path, rc.mesh, rc.layout);
  rc.write(w, 1);
  const std::vector<std::vector<double>> shortNodal(3, std::vector<double>(2));
  expectThrowWith<RunError>([&] { w.writeStep(1.0, shortNodal, {}, {0, 0}); }, {f.path, "nodal"});
  EXPECT_EQ(w.stepsWritten(), 1);
  rc.write(w, 2);  // a rejected step leaves the writer usable
  EXPECT_EQ(w.stepsWritten(), 2);
}

}  // namespace
}  // namespace shrike
