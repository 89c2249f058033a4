#include "core/io/Results.hpp"

#include <cmath>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/io/Exodus.hpp"

namespace shrike {

namespace {
// Packed per particle for the gather: gid, part, x0[3], x[3], v[3], then the element fields.
constexpr int kHead = 11;
}  // namespace

std::vector<std::string> Results::particleFields() {
  return {"DENSITY",         "PRESSURE",         "VON_MISES", "PLASTIC_STRAIN",
          "INTERNAL_ENERGY", "SMOOTHING_LENGTH", "NEIGHBOURS", "STATUS",
          "MASS"};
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
  }
  return out;
}
}  // namespace

Results::Results(const std::string& file, const Model& model,
                 const std::vector<std::string>& globals)
    : file_(file) {
  const Comm& comm = Comm::world();
  const int nf = int(particleFields().size());
  const int stride = kHead + nf;
  auto all = comm.gather(pack(model.particles));
  numParticles_ = comm.sumAll((long long)model.particles.numOwned);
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

  // One SPHERE block per part, in gid order (parts number their particles contiguously).
  MeshData out;
  out.title = "shrike results";
  blockOfPart_.assign(model.partNames.size(), -1);
  for (long long g = 0; g < numParticles_; ++g) {
    const int part = partOf[size_t(g)];
    if (blockOfPart_[size_t(part)] < 0) {
      blockOfPart_[size_t(part)] = int(out.blocks.size());
      MeshBlock b;
      b.id = int(out.blocks.size()) + 1;
      b.name = model.partNames[size_t(part)];
      b.type = ElementType::Sphere;
      out.blocks.push_back(b);
      blockFirstGid_.push_back(g + 1);
      blockSize_.push_back(0);
    }
    const int bi = blockOfPart_[size_t(part)];
    if (blockFirstGid_[size_t(bi)] + blockSize_[size_t(bi)] != g + 1)
      throw std::logic_error("particles of part '" + model.partNames[size_t(part)] +
                             "' do not have contiguous global ids");
    out.blocks[size_t(bi)].connectivity.push_back(int(g));
    out.blocks[size_t(bi)].elementIds.push_back(g + 1);
    blockSize_[size_t(bi)]++;
    out.x.push_back(x0_[size_t(g) * 3]);
    out.y.push_back(x0_[size_t(g) * 3 + 1]);
    out.z.push_back(x0_[size_t(g) * 3 + 2]);
    out.nodeIds.push_back(g + 1);
  }
  ExodusLayout layout;
  layout.nodal = {"DISPLX", "DISPLY", "DISPLZ", "VELX", "VELY", "VELZ"};
  layout.element = particleFields();
  layout.global = globals;
  writer_ = std::make_unique<ExodusWriter>(file, out, layout);
}

Results::~Results() = default;

int Results::stepsWritten() const { return writer_ ? writer_->stepsWritten() : 0; }

void Results::write(const Model& model, const std::vector<double>& globals) {
  const Comm& comm = Comm::world();
  const int nf = int(particleFields().size());
  const int stride = kHead + nf;
  auto all = comm.gather(pack(model.particles));
  if (!comm.root()) return;
  const size_t n = size_t(numParticles_);
  if (all.size() / stride != n)
    throw RunError("output: " + std::to_string(all.size() / stride) + " particles gathered, " +
                   std::to_string(n) + " expected - particles were lost or duplicated");
  std::vector<std::vector<double>> nodal(6, std::vector<double>(n, 0.0));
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
      nodal[size_t(d)][g] = o[5 + d] - x0_[g * 3 + d];
      nodal[size_t(3 + d)][g] = o[8 + d];
    }
    for (int f = 0; f < nf; ++f) fields[size_t(f)][g] = o[kHead + f];
  }
  std::vector<std::vector<std::vector<double>>> element(blockSize_.size());
  for (size_t b = 0; b < blockSize_.size(); ++b) {
    const size_t first = size_t(blockFirstGid_[b] - 1);
    for (int f = 0; f < nf; ++f)
      element[b].emplace_back(fields[size_t(f)].begin() + long(first),
                              fields[size_t(f)].begin() + long(first + size_t(blockSize_[b])));
  }
  writer_->writeStep(model.t.time, nodal, element, globals);
}

}  // namespace shrike
