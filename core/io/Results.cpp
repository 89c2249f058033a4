#include "core/io/Results.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/io/Exodus.hpp"

namespace shrike {

namespace {
// Packed per particle for the gather: gid, part, x0[3], x[3], v[3], then the element fields.
constexpr int kHead = 11;
}  // namespace

std::vector<std::string> Results::particleFields() {
  return {"DENSITY",          "PRESSURE",   "VON_MISES", "PLASTIC_STRAIN", "INTERNAL_ENERGY",
          "SMOOTHING_LENGTH", "NEIGHBOURS", "STATUS",    "MASS",           "DAMAGE",
          "FAILED_POINTS",    "TEMPERATURE"};
}

namespace {
std::vector<double> pack(const ParticleSet& P) {
  const int nf = int(Results::particleFields().size());
  const int stride = kHead + nf;
  auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), P.gid);
  auto part = Kokkos::create_mirror_view_and_copy(HostSpace(), P.part);
  auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x0);
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), P.x);
  auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), P.v);
  auto rho = Kokkos::create_mirror_view_and_copy(HostSpace(), P.rho);
  auto p = Kokkos::create_mirror_view_and_copy(HostSpace(), P.p);
  auto S = Kokkos::create_mirror_view_and_copy(HostSpace(), P.S);
  auto epsp = Kokkos::create_mirror_view_and_copy(HostSpace(), P.epsp);
  auto e = Kokkos::create_mirror_view_and_copy(HostSpace(), P.e);
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), P.h);
  auto nb = Kokkos::create_mirror_view_and_copy(HostSpace(), P.neighbours);
  auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), P.status);
  auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), P.m);
  auto dmg = Kokkos::create_mirror_view_and_copy(HostSpace(), P.damage);
  auto T = Kokkos::create_mirror_view_and_copy(HostSpace(), P.temperature);
  std::vector<double> out(size_t(P.numOwned) * stride);
  for (int i = 0; i < P.numOwned; ++i) {
    double* o = &out[size_t(i) * stride];
    o[0] = double(gid(i));
    o[1] = part(i);
    for (int d = 0; d < 3; ++d) o[2 + d] = x0(i, d), o[5 + d] = x(i, d), o[8 + d] = v(i, d);
    // Von Mises stress of the deviator: sqrt(3/2 S:S) (theory.md §3).
    const double ss = S(i, 0) * S(i, 0) + S(i, 1) * S(i, 1) + S(i, 2) * S(i, 2) +
                      2 * (S(i, 3) * S(i, 3) + S(i, 4) * S(i, 4) + S(i, 5) * S(i, 5));
    double* f = o + kHead;
    f[0] = rho(i), f[1] = p(i), f[2] = std::sqrt(1.5 * ss), f[3] = epsp(i), f[4] = e(i);
    f[5] = h(i), f[6] = nb(i), f[7] = st(i), f[8] = m(i);
    // Damage (theory.md eq. (58)) and failure: 1 for a particle failed (eroded), else 0.
    f[9] = dmg(i), f[10] = st(i) == kEroded ? 1 : 0;
    f[11] = T(i);  // K (theory.md eq. (26b)); 0 for materials without a temperature
  }
  return out;
}
// FE nodes (the counted copies): gid, x0[3], x[3], v[3], contact force[3] (every copy holds the
// whole contact force, rigid bodies' nodes too: Model::addNodeLoads).
constexpr int kNodeStride = 13;
std::vector<double> packNodes(const NodeData& N) {
  std::vector<double> out;
  if (N.count == 0) return out;
  auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), N.gid);
  auto counted = Kokkos::create_mirror_view_and_copy(HostSpace(), N.counted);
  auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x0);
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), N.x);
  auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), N.v);
  auto fc = Kokkos::create_mirror_view_and_copy(HostSpace(), N.fc);
  for (int i = 0; i < N.count; ++i) {
    if (!counted(i)) continue;
    out.push_back(double(gid(i)));
    for (int d = 0; d < 3; ++d) out.push_back(x0(i, d));
    for (int d = 0; d < 3; ++d) out.push_back(x(i, d));
    for (int d = 0; d < 3; ++d) out.push_back(v(i, d));
    for (int d = 0; d < 3; ++d) out.push_back(fc(i, d));
  }
  return out;
}

// FE elements of block b held (and counted) here: gid, then the node gids (`withNodes`) or the
// fields of Results::particleFields() (von Mises, plastic strain, damage and temperature: the
// largest over the element's points; FAILED_POINTS the number of failed points, e.g. a shell's
// failed layers; the other fields their mean).
std::vector<double> packElements(const Model& model, size_t b, bool withNodes) {
  const ElementBlockData& E = model.elements[b];
  std::vector<double> out;
  const int n = E.numElements();
  if (n == 0 || (E.body >= 0 && !Comm::world().root())) return out;
  auto gid = Kokkos::create_mirror_view_and_copy(HostSpace(), E.gid);
  if (withNodes) {
    auto conn = Kokkos::create_mirror_view_and_copy(HostSpace(), E.connectivity);
    auto ngid = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.gid);
    for (int e = 0; e < n; ++e) {
      out.push_back(double(gid(e)));
      for (size_t a = 0; a < conn.extent(1); ++a) out.push_back(double(ngid(conn(e, int(a)))));
    }
    return out;
  }
  auto rho = Kokkos::create_mirror_view_and_copy(HostSpace(), E.rho);
  auto p = Kokkos::create_mirror_view_and_copy(HostSpace(), E.p);
  auto S = Kokkos::create_mirror_view_and_copy(HostSpace(), E.S);
  auto epsp = Kokkos::create_mirror_view_and_copy(HostSpace(), E.epsp);
  auto ie = Kokkos::create_mirror_view_and_copy(HostSpace(), E.e);
  auto st = Kokkos::create_mirror_view_and_copy(HostSpace(), E.status);
  auto m = Kokkos::create_mirror_view_and_copy(HostSpace(), E.mass);
  auto dmg = Kokkos::create_mirror_view_and_copy(HostSpace(), E.damage);
  auto pst = Kokkos::create_mirror_view_and_copy(HostSpace(), E.pointStatus);
  auto T = Kokkos::create_mirror_view_and_copy(HostSpace(), E.temperature);
  const int per = E.pointsPerElement();
  for (int e = 0; e < n; ++e) {
    double r = 0, pr = 0, vm = 0, ep = 0, en = 0, dm = 0, failed = 0, tm = 0;
    for (int k = e * per; k < (e + 1) * per; ++k) {
      const double ss = S(k, 0) * S(k, 0) + S(k, 1) * S(k, 1) + S(k, 2) * S(k, 2) +
                        2 * (S(k, 3) * S(k, 3) + S(k, 4) * S(k, 4) + S(k, 5) * S(k, 5));
      r += rho(k) / per, pr += p(k) / per, en += ie(k) / per;
      vm = std::max(vm, std::sqrt(1.5 * ss)), ep = std::max(ep, epsp(k));
      dm = std::max(dm, dmg(k)), failed += pst(k) != 0 ? 1 : 0, tm = std::max(tm, T(k));
    }
    const double f[] = {double(gid(e)), r,    pr, vm,     ep, en, 0, 0,
                        double(st(e)),  m(e), dm, failed, tm};
    out.insert(out.end(), f, f + 13);
  }
  return out;
}

}  // namespace

Results::Results(const std::string& file, const Model& model,
                 const std::vector<std::string>& globals)
    : file_(file) {
  open(model, globals, nullptr);
}

Results::Results(const std::string& file, const Model& model,
                 const std::vector<std::string>& globals, double keepUpTo)
    : file_(file) {
  open(model, globals, &keepUpTo);
}

void Results::open(const Model& model, const std::vector<std::string>& globals,
                   const double* keepUpTo) {
  const std::string& file = file_;
  const Comm& comm = Comm::world();
  const int nf = int(particleFields().size());
  const int stride = kHead + nf;
  auto all = comm.gather(pack(model.particles));
  numParticles_ = comm.sumAll((long long)model.particles.numOwned);
  const std::vector<double> feNodesAll = comm.gather(packNodes(model.nodes));
  std::vector<std::vector<double>> feElementsAll;
  for (size_t b = 0; b < model.elements.size(); ++b)
    feElementsAll.push_back(comm.gather(packElements(model, b, true)));
  if (!comm.root()) return;

  // Reference positions and part of every particle, by global id (1..N).
  x0_.assign(size_t(numParticles_) * 3, 0.0);
  std::vector<int> partOf(size_t(numParticles_), -1);
  for (size_t k = 0; k < all.size() / stride; ++k) {
    const double* o = &all[k * stride];
    const long long g = (long long)o[0];
    if (g < 1 || g > numParticles_)
      throw std::logic_error("particle global ids must be 1..N for the output");
    partOf[size_t(g - 1)] = int(o[1]);
    for (int d = 0; d < 3; ++d) x0_[size_t(g - 1) * 3 + d] = o[2 + d];
  }

  MeshData out;
  out.title = "shrike results";
  // The input's numbering is kept (issue 19): blocks read from the mesh keep their ids and
  // names, nodes and elements their ids; generated blocks, nodes and elements are numbered after
  // every id of the input mesh and of the FE parts.
  const MeshData& mesh = model.mesh;
  int nextBlockId = 0;
  long long nextNodeId = 0, nextElementId = 0;
  for (const auto& b : mesh.blocks) {
    nextBlockId = std::max(nextBlockId, b.id);
    for (long long g : b.elementIds) nextElementId = std::max(nextElementId, g);
  }
  for (long long g : mesh.nodeIds) nextNodeId = std::max(nextNodeId, g);
  // FE nodes first (ordered by mesh node id), then the FE blocks.
  {
    for (size_t k = 0; k + kNodeStride <= feNodesAll.size(); k += kNodeStride)
      feNodeOrder_.push_back((long long)feNodesAll[k]);
    std::sort(feNodeOrder_.begin(), feNodeOrder_.end());
    feNodeOrder_.erase(std::unique(feNodeOrder_.begin(), feNodeOrder_.end()), feNodeOrder_.end());
    out.x.assign(feNodeOrder_.size(), 0), out.y = out.x, out.z = out.x;
    feX0_.assign(3 * feNodeOrder_.size(), 0.0);
    for (size_t k = 0; k + kNodeStride <= feNodesAll.size(); k += kNodeStride) {
      const size_t i = feIndex((long long)feNodesAll[k]);
      for (int d = 0; d < 3; ++d) feX0_[3 * i + size_t(d)] = feNodesAll[k + 1 + size_t(d)];
      out.x[i] = feNodesAll[k + 1], out.y[i] = feNodesAll[k + 2], out.z[i] = feNodesAll[k + 3];
    }
    for (size_t i = 0; i < feNodeOrder_.size(); ++i) out.nodeIds.push_back(feNodeOrder_[i]);
    if (!feNodeOrder_.empty()) nextNodeId = std::max(nextNodeId, feNodeOrder_.back());
    for (size_t b = 0; b < feElementsAll.size(); ++b) {
      const ElementBlockData& E = model.elements[b];
      MeshBlock blk;
      blk.id = E.meshBlock >= 0 ? mesh.blocks[size_t(E.meshBlock)].id : 0;  // 0: numbered below
      blk.name = E.name;
      blk.type = E.type;
      const int npe = nodesPerElement(E.type);
      std::vector<std::pair<long long, size_t>> order;  // by element id
      const auto& rows = feElementsAll[b];
      for (size_t k = 0; k + size_t(npe) + 1 <= rows.size(); k += size_t(npe) + 1)
        order.emplace_back((long long)rows[k], k);
      std::sort(order.begin(), order.end());
      std::vector<long long> ids;
      for (const auto& [g, k] : order) {
        blk.elementIds.push_back(g);
        nextElementId = std::max(nextElementId, g);
        for (int a = 0; a < npe; ++a)
          blk.connectivity.push_back(int(feIndex((long long)rows[k + 1 + size_t(a)])));
        ids.push_back(g);
      }
      feElementIds_.push_back(ids);
      out.blocks.push_back(blk);
    }
  }
  const long long nodeShift = (long long)feNodeOrder_.size();  // index of the first particle
  feBlocks_ = int(out.blocks.size());

  // One SPHERE block per part, in gid order (parts number their particles contiguously); a part
  // read from a SPHERE block takes that block's id, name, element and node ids.
  std::vector<const Model::ParticleSource*> sourceOf(model.partNames.size(), nullptr);
  for (const auto& src : model.particleSources) sourceOf[size_t(src.part)] = &src;
  std::vector<long long> gidOfNode(size_t(mesh.numNodes()), 0);  // input node -> particle gid
  blockOfPart_.assign(model.partNames.size(), -1);
  for (long long g = 0; g < numParticles_; ++g) {
    const int part = partOf[size_t(g)];
    const Model::ParticleSource* src = sourceOf[size_t(part)];
    const MeshBlock* in = src ? &mesh.blocks[size_t(src->meshBlock)] : nullptr;
    if (blockOfPart_[size_t(part)] < 0) {
      blockOfPart_[size_t(part)] = int(out.blocks.size()) - feBlocks_;
      MeshBlock b;
      b.id = in ? in->id : 0;
      b.name = in ? in->name : model.partNames[size_t(part)];
      b.type = ElementType::Sphere;
      out.blocks.push_back(b);
      blockFirstGid_.push_back(g + 1);
      blockSize_.push_back(0);
    }
    const int bi = blockOfPart_[size_t(part)];
    MeshBlock& block = out.blocks[size_t(bi + feBlocks_)];
    if (blockFirstGid_[size_t(bi)] + blockSize_[size_t(bi)] != g + 1)
      throw std::logic_error("particles of part '" + model.partNames[size_t(part)] +
                             "' do not have contiguous global ids");
    const long long e = g + 1 - (src ? src->firstGid : 0);  // the element in its input block
    const bool kept = in && e >= 0 && e < in->numElements();
    block.connectivity.push_back(int(nodeShift + g));
    block.elementIds.push_back(kept ? in->elementIds[size_t(e)] : 0);
    blockSize_[size_t(bi)]++;
    out.x.push_back(x0_[size_t(g) * 3]);
    out.y.push_back(x0_[size_t(g) * 3 + 1]);
    out.z.push_back(x0_[size_t(g) * 3 + 2]);
    const int node = kept ? in->connectivity[size_t(e)] : -1;
    if (node >= 0) gidOfNode[size_t(node)] = g + 1;
    out.nodeIds.push_back(node >= 0 ? mesh.nodeIds[size_t(node)] : 0);
  }
  // The generated ones numbered after the input's.
  for (auto& b : out.blocks) {
    if (b.id == 0) b.id = ++nextBlockId;
    for (auto& g : b.elementIds)
      if (g == 0) g = ++nextElementId;
  }
  for (auto& g : out.nodeIds)
    if (g == 0) g = ++nextNodeId;

  // The input's node sets and side sets, on the nodes and elements written (a set none of whose
  // members is written, e.g. on a block no part reads, is left out).
  for (const auto& ns : mesh.nodeSets) {
    NodeSetData o;
    o.id = ns.id, o.name = ns.name;
    for (int nd : ns.nodes) {
      const long long id = mesh.nodeIds[size_t(nd)];
      if (gidOfNode[size_t(nd)] > 0)
        o.nodes.push_back(int(nodeShift + gidOfNode[size_t(nd)] - 1));
      else if (std::binary_search(feNodeOrder_.begin(), feNodeOrder_.end(), id))
        o.nodes.push_back(int(feIndex(id)));
    }
    if (!o.nodes.empty()) out.nodeSets.push_back(std::move(o));
  }
  if (!mesh.sideSets.empty()) {
    std::vector<int> firstOfBlock;  // input: the first element of each block (concatenated)
    int count = 0;
    for (const auto& b : mesh.blocks) firstOfBlock.push_back(count), count += b.numElements();
    std::vector<int> outBlockOf(mesh.blocks.size(), -1), outFirst;
    int written = 0;
    for (int b = 0; b < int(out.blocks.size()); ++b) {
      if (b < feBlocks_ && model.elements[size_t(b)].meshBlock >= 0)
        outBlockOf[size_t(model.elements[size_t(b)].meshBlock)] = b;
      outFirst.push_back(written), written += out.blocks[size_t(b)].numElements();
    }
    for (const auto& ss : mesh.sideSets) {
      SideSetData o;
      o.id = ss.id, o.name = ss.name;
      for (size_t k = 0; k < ss.elements.size(); ++k) {
        const int el = ss.elements[k];
        const int b = int(std::upper_bound(firstOfBlock.begin(), firstOfBlock.end(), el) -
                          firstOfBlock.begin()) -
                      1;
        const int ob = b >= 0 ? outBlockOf[size_t(b)] : -1;
        if (ob < 0) continue;
        const long long id =
            mesh.blocks[size_t(b)].elementIds[size_t(el - firstOfBlock[size_t(b)])];
        const auto& ids = feElementIds_[size_t(ob)];
        const auto it = std::lower_bound(ids.begin(), ids.end(), id);
        if (it == ids.end() || *it != id) continue;
        o.elements.push_back(outFirst[size_t(ob)] + int(it - ids.begin()));
        o.sides.push_back(ss.sides[k]);
      }
      if (!o.elements.empty()) out.sideSets.push_back(std::move(o));
    }
  }
  ExodusLayout layout;
  layout.nodal = {"DISPLX", "DISPLY",         "DISPLZ",         "VELX",          "VELY",
                  "VELZ",   "CONTACT_FORCEX", "CONTACT_FORCEY", "CONTACT_FORCEZ"};
  layout.element = particleFields();
  layout.global = globals;
  // FE blocks have no smoothing length or neighbour count.
  for (size_t b = 0; b < out.blocks.size(); ++b) {
    std::vector<int> t(layout.element.size(), 1);
    if (int(b) < feBlocks_) t[5] = t[6] = 0;
    layout.truth.push_back(t);
  }
  // A restart into a directory without the earlier results starts a new series.
  std::error_code ec;
  writer_ = keepUpTo && std::filesystem::exists(file, ec)
                ? std::make_unique<ExodusWriter>(file, out, layout, *keepUpTo)
                : std::make_unique<ExodusWriter>(file, out, layout);
}

Results::~Results() = default;

int Results::stepsWritten() const {
  return writer_ ? writer_->stepsWritten() : 0;
}

void Results::write(const Model& model, const std::vector<double>& globals) {
  const Comm& comm = Comm::world();
  const int nf = int(particleFields().size());
  const int stride = kHead + nf;
  auto all = comm.gather(pack(model.particles));
  const std::vector<double> feNodesAll = comm.gather(packNodes(model.nodes));
  std::vector<std::vector<double>> feElementsAll;
  for (size_t b = 0; b < model.elements.size(); ++b)
    feElementsAll.push_back(comm.gather(packElements(model, b, false)));
  if (!comm.root()) return;
  const size_t n = size_t(numParticles_);
  const size_t nfe = feNodeOrder_.size();
  if (all.size() / stride != n)
    throw RunError("output: " + std::to_string(all.size() / stride) + " particles gathered, " +
                   std::to_string(n) + " expected - particles were lost or duplicated");
  std::vector<std::vector<double>> nodal(9, std::vector<double>(nfe + n, 0.0));
  if (feNodesAll.size() != kNodeStride * nfe)
    throw RunError("output: " + std::to_string(feNodesAll.size() / kNodeStride) +
                   " FE nodes gathered, " + std::to_string(nfe) + " expected");
  for (size_t k = 0; k < feNodesAll.size(); k += kNodeStride) {
    const size_t i = feIndex((long long)feNodesAll[k]);
    for (int d = 0; d < 3; ++d) {
      nodal[size_t(d)][i] = feNodesAll[k + 4 + size_t(d)] - feX0_[3 * i + size_t(d)];
      nodal[size_t(3 + d)][i] = feNodesAll[k + 7 + size_t(d)];
      nodal[size_t(6 + d)][i] = feNodesAll[k + 10 + size_t(d)];
    }
  }
  std::vector<std::vector<double>> fields(size_t(nf), std::vector<double>(n, 0.0));
  std::vector<char> seen(n, 0);
  for (size_t k = 0; k < n; ++k) {
    const double* o = &all[k * stride];
    const size_t g = size_t((long long)o[0] - 1);
    if (g >= n || seen[g])
      throw RunError("output: particle global id " + std::to_string(g + 1) +
                     " missing or duplicated");
    seen[g] = 1;
    for (int d = 0; d < 3; ++d) {
      nodal[size_t(d)][nfe + g] = o[5 + d] - x0_[g * 3 + d];
      nodal[size_t(3 + d)][nfe + g] = o[8 + d];
    }
    for (int f = 0; f < nf; ++f) fields[size_t(f)][g] = o[kHead + f];
  }
  std::vector<std::vector<std::vector<double>>> element;
  for (size_t b = 0; b < feElementsAll.size(); ++b) {
    const auto& ids = feElementIds_[b];
    std::vector<std::vector<double>> vals(size_t(nf), std::vector<double>(ids.size(), 0.0));
    const auto& rows = feElementsAll[b];
    if (rows.size() != ids.size() * size_t(nf + 1))
      throw RunError("output: elements of block '" + model.elements[b].name +
                     "' lost or duplicated in the gather");
    for (size_t k = 0; k < rows.size(); k += size_t(nf + 1)) {
      const size_t j =
          size_t(std::lower_bound(ids.begin(), ids.end(), (long long)rows[k]) - ids.begin());
      for (int f = 0; f < nf; ++f) vals[size_t(f)][j] = rows[k + 1 + size_t(f)];
    }
    vals[5].clear(), vals[6].clear();  // not defined on FE blocks (truth table)
    element.push_back(std::move(vals));
  }
  for (size_t b = 0; b < blockSize_.size(); ++b) {
    const size_t first = size_t(blockFirstGid_[b] - 1);
    element.emplace_back();
    for (int f = 0; f < nf; ++f)
      element.back().emplace_back(fields[size_t(f)].begin() + long(first),
                                  fields[size_t(f)].begin() + long(first + size_t(blockSize_[b])));
  }
  writer_->writeStep(model.t.time, nodal, element, globals);
}

}  // namespace shrike
