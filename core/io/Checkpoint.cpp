#include "core/io/Checkpoint.hpp"

#include <hdf5.h>
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <type_traits>

#include "core/Comm.hpp"
#include "core/comm/MpiWorld.hpp"
#include "core/Error.hpp"
#include "core/Model.hpp"

namespace shrike {

namespace {

constexpr const char* kFormat = "shrike checkpoint";
// 2: every dataset carries a checksum of its data (attribute "checksum").
// 3: accumulated works and forces kept as exact sums (their words, core/ExactSum.hpp).
// 4: the particles' and element points' temperature (theory.md eq. (26b)).
constexpr int kVersion = 4;
constexpr const char* kChecksum = "checksum";

// HDF5 handles closed at scope exit.
struct Handle {
  hid_t id = -1;
  herr_t (*close)(hid_t) = nullptr;
  Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  ~Handle() {
    if (id >= 0 && close) close(id);
  }
  Handle(Handle&& o) noexcept : id(o.id), close(o.close) { o.id = -1; }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id; }
  bool ok() const { return id >= 0; }
};

void quiet() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

std::string joinPath(const std::string& scope, const std::string& name) {
  return scope.empty() ? name : scope + "/" + name;
}

// Every intermediate link of `path` exists (H5Lexists fails on a missing parent).
bool exists(hid_t file, const std::string& path) {
  size_t pos = 0;
  while (true) {
    const size_t next = path.find('/', pos);
    const std::string head = path.substr(0, next);
    if (H5Lexists(file, head.c_str(), H5P_DEFAULT) <= 0) return false;
    if (next == std::string::npos) return true;
    pos = next + 1;
  }
}

// The checksum of a dataset's data (HDF5 checksums only its metadata): the sum modulo 2^64 of a
// hash of every element's index and bits. A sum, so that each rank adds its own elements (its
// point selection) and the ranks' shares are added up; any change of one element's bits
// changes it (but for a chance of 2^-64).
uint64_t mix64(uint64_t z) {  // splitmix64's finaliser
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
uint64_t elementHash(uint64_t index, const void* element) {
  uint64_t bits;
  std::memcpy(&bits, element, sizeof bits);
  return mix64(bits ^ mix64(index));
}
// The sum of every rank's share (collective).
uint64_t sumShares(uint64_t mine) {
  const std::vector<long long> all =
      Comm::world().allGather(std::vector<long long>{(long long)mine});
  uint64_t s = 0;
  for (long long x : all) s += uint64_t(x);
  return s;
}

}  // namespace

void StateWriter::gathered(const std::string& name, const std::vector<double>& mine) {
  values(name, Comm::world().allGather(mine));
}

long long StateReader::totalOverRanks(long long mine) const {
  return Comm::world().sumAll(mine);
}

namespace {

class H5Writer : public StateWriter {
 public:
  explicit H5Writer(const std::string& file) : file_(file) {
    quiet();
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_fapl_mpio(fapl, mpiWorld(), MPI_INFO_NULL);
    // The 1.10 format: checksummed metadata (a damaged file is detected on open) and attributes
    // of any size (the resolved input).
    H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
    id_ = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    if (id_ < 0) fail("cannot create the file");
    lcpl_ = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl_, 1);
    text("format", kFormat);
    values("version", {double(kVersion)});
    values("ranks", {double(Comm::world().size())});
  }
  ~H5Writer() override {
    if (lcpl_ >= 0) H5Pclose(lcpl_);
    if (id_ >= 0) H5Fclose(id_);
  }
  void finish() {
    H5Pclose(lcpl_);
    lcpl_ = -1;
    const herr_t rc = H5Fclose(id_);
    id_ = -1;
    if (Comm::world().anyAll(rc < 0)) fail("closing (flushing) the file failed");
  }

  void values(const std::string& name, const std::vector<double>& v) override {
    const hsize_t n = v.size();
    write2d(joinPath(scope_, name), H5T_NATIVE_DOUBLE, {n},
            Comm::world().root() ? v.data() : nullptr);
  }

  void rankValues(const std::string& name, const std::vector<double>& v) override {
    const Comm& comm = Comm::world();
    const std::vector<double> all = comm.gather(v);
    if (comm.root() && all.size() != v.size() * size_t(comm.size()))
      throw std::logic_error("checkpoint: '" + name + "' has different counts on the ranks");
    write2d(joinPath(scope_, name), H5T_NATIVE_DOUBLE, {hsize_t(comm.size()), hsize_t(v.size())},
            comm.root() ? all.data() : nullptr);
  }

  void text(const std::string& name, const std::string& s) override {
    // Attributes are metadata: every rank writes the same value.
    const std::string path = joinPath(scope_, name);
    const size_t slash = path.rfind('/');
    const std::string group = slash == std::string::npos ? "/" : path.substr(0, slash);
    const std::string attr = slash == std::string::npos ? path : path.substr(slash + 1);
    ensureGroup(group);
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type, std::max<size_t>(s.size(), 1));
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate_by_name(id_, group.c_str(), attr.c_str(), type, space, H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT),
             H5Aclose);
    std::string buf = s.empty() ? std::string(1, '\0') : s;
    if (!a.ok() || H5Awrite(a, type, buf.data()) < 0) fail("writing '" + path + "'");
  }

  void items(const std::string& group, const std::string& field, const std::vector<long long>& keys,
             const std::vector<double>& rows, int per) override {
    const Comm& comm = Comm::world();
    const std::string g = joinPath(scope_, group);
    auto it = keys_.find(g);
    if (it == keys_.end()) {
      std::vector<long long> all = comm.allGather(keys);
      std::sort(all.begin(), all.end());
      if (std::adjacent_find(all.begin(), all.end()) != all.end())
        throw std::logic_error("checkpoint: group '" + g + "' has a key on more than one rank");
      write2d(g + "/keys", H5T_NATIVE_LLONG, {hsize_t(all.size())},
              comm.root() ? all.data() : nullptr);
      it = keys_.emplace(g, std::move(all)).first;
    }
    const auto& all = it->second;
    if (rows.size() != keys.size() * size_t(per))
      throw std::logic_error("checkpoint: '" + g + "/" + field + "': rows do not match the keys");
    // Every rank writes its rows where its keys are (a point selection), independently.
    std::vector<hsize_t> coords;
    coords.reserve(2 * rows.size());
    for (long long k : keys) {
      const auto pos = std::lower_bound(all.begin(), all.end(), k);
      if (pos == all.end() || *pos != k)
        throw std::logic_error("checkpoint: '" + g + "': keys differ between fields");
      for (int c = 0; c < per; ++c)
        coords.push_back(hsize_t(pos - all.begin())), coords.push_back(hsize_t(c));
    }
    const std::string path = g + "/" + field;
    Handle space(H5Screate_simple(
                     2, std::array<hsize_t, 2>{hsize_t(all.size()), hsize_t(per)}.data(), nullptr),
                 H5Sclose);
    Handle d(
        H5Dcreate2(id_, path.c_str(), H5T_NATIVE_DOUBLE, space, lcpl_, H5P_DEFAULT, H5P_DEFAULT),
        H5Dclose);
    if (!d.ok()) fail("creating '" + path + "'");
    bool bad = false;
    if (!rows.empty()) {
      Handle mem(H5Screate_simple(1, std::array<hsize_t, 1>{hsize_t(rows.size())}.data(), nullptr),
                 H5Sclose);
      H5Sselect_elements(space, H5S_SELECT_SET, rows.size(), coords.data());
      bad = H5Dwrite(d, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, rows.data()) < 0;
    }
    uint64_t mine = 0;
    for (size_t k = 0; k < rows.size(); ++k)
      mine += elementHash(coords[2 * k] * hsize_t(per) + coords[2 * k + 1], &rows[k]);
    const bool summed = writeChecksum(d, sumShares(mine));  // collective: on every rank
    bad = !summed || bad;
    if (comm.anyAll(bad)) fail("writing '" + path + "'");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw RunError("checkpoint '" + file_ + "': " + what);
  }
  void ensureGroup(const std::string& group) {
    if (group == "/" || exists(id_, group)) return;
    Handle g(H5Gcreate2(id_, group.c_str(), lcpl_, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!g.ok()) fail("creating group '" + group + "'");
  }
  // A dataset of dims written by rank 0 from `data` (nullptr on the other ranks).
  void write2d(const std::string& path, hid_t type, std::vector<hsize_t> dims, const void* data) {
    Handle space(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose);
    Handle d(H5Dcreate2(id_, path.c_str(), type, space, lcpl_, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
    if (!d.ok()) fail("creating '" + path + "'");
    hsize_t n = 1;
    for (hsize_t x : dims) n *= x;
    bool bad = data && n > 0 && H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0;
    uint64_t mine = 0;  // rank 0's data (8-byte elements: doubles, long longs)
    if (data)
      for (hsize_t k = 0; k < n; ++k)
        mine += elementHash(k, static_cast<const char*>(data) + 8 * k);
    const bool summed = writeChecksum(d, sumShares(mine));  // collective: on every rank
    bad = !summed || bad;
    if (Comm::world().anyAll(bad)) fail("writing '" + path + "'");
  }
  // The checksum attribute of dataset d (metadata: every rank writes the same value).
  static bool writeChecksum(hid_t d, uint64_t sum) {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(d, kChecksum, H5T_STD_U64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    return a.ok() && H5Awrite(a, H5T_NATIVE_UINT64, &sum) >= 0;
  }

  std::string file_;
  hid_t id_ = -1, lcpl_ = -1;
  std::map<std::string, std::vector<long long>> keys_;
};

class H5Reader : public StateReader {
 public:
  explicit H5Reader(const std::string& file) {
    file_ = file;
    quiet();
    std::string error;
    if (Comm::world().root()) {
      std::error_code ec;
      if (!std::filesystem::exists(file, ec))
        error = "no such file";
      else if (std::filesystem::is_directory(file, ec))
        error = "is a directory";
      else if (H5Fis_hdf5(file.c_str()) <= 0)
        error = "not an HDF5 file (or a truncated one)";
    }
    error = Comm::world().broadcast(error);
    if (!error.empty()) fail(error);
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_fapl_mpio(fapl, mpiWorld(), MPI_INFO_NULL);
    id_ = H5Fopen(file.c_str(), H5F_ACC_RDONLY, fapl);
    if (Comm::world().anyAll(id_ < 0))
      fail("the HDF5 file cannot be opened (damaged or truncated)");
    if (!has("format") && !hasAttr("/", "format")) fail("not a Shrike checkpoint (no 'format')");
    if (text("format") != kFormat)
      fail("not a Shrike checkpoint (format '" + text("format") + "')");
    const auto v = values("version");
    if (v.size() != 1 || v[0] != kVersion)
      fail("checkpoint format version " +
           (v.empty() ? std::string("?") : std::to_string(int(v[0]))) +
           ", this program reads version " + std::to_string(kVersion));
    ranks_ = int(values("ranks").at(0));
    verifyChecksums();
  }
  ~H5Reader() override {
    if (id_ >= 0) H5Fclose(id_);
  }

  bool has(const std::string& name) const override { return exists(id_, joinPath(scope_, name)); }

  std::vector<double> values(const std::string& name) const override {
    std::vector<hsize_t> dims;
    const std::string path = joinPath(scope_, name);
    Handle d = open(path, dims);
    hsize_t n = 1;
    for (hsize_t x : dims) n *= x;
    std::vector<double> v(n);
    if (n > 0 && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      fail("reading '" + path + "' failed (damaged file)");
    return v;
  }

  std::vector<double> rankValues(const std::string& name) const override {
    std::vector<hsize_t> dims;
    const std::string path = joinPath(scope_, name);
    { Handle d = open(path, dims); }
    if (dims.size() != 2 || int(dims[0]) != ranks_) fail("'" + path + "' is not one row per rank");
    const std::vector<double> all = values(name);
    const size_t n = size_t(dims[1]);
    const Comm& comm = Comm::world();
    std::vector<double> v(n, 0.0);
    if (ranks_ == comm.size()) {
      for (size_t k = 0; k < n; ++k) v[k] = all[size_t(comm.rank()) * n + k];
    } else if (comm.root()) {
      for (int r = 0; r < ranks_; ++r)
        for (size_t k = 0; k < n; ++k) v[k] += all[size_t(r) * n + k];
    }
    return v;
  }

  std::string text(const std::string& name) const override {
    const std::string path = joinPath(scope_, name);
    const size_t slash = path.rfind('/');
    const std::string group = slash == std::string::npos ? "/" : path.substr(0, slash);
    const std::string attr = slash == std::string::npos ? path : path.substr(slash + 1);
    if (!hasAttr(group, attr)) fail("'" + path + "' is missing");
    Handle a(H5Aopen_by_name(id_, group.c_str(), attr.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    Handle type(H5Aget_type(a), H5Tclose);
    if (!type.ok() || H5Tget_class(type) != H5T_STRING) fail("'" + path + "' is not a string");
    const size_t n = H5Tget_size(type);
    std::string s(n, '\0');
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem, n);
    if (H5Aread(a, mem, s.data()) < 0) fail("reading '" + path + "' failed");
    s.resize(std::strlen(s.c_str()) < n ? std::strlen(s.c_str()) : n);
    return s;
  }

  long long count(const std::string& group) const override {
    const std::string path = joinPath(scope_, group) + "/keys";
    if (!exists(id_, path)) return 0;
    return (long long)keysOf(joinPath(scope_, group)).size();
  }

  std::vector<double> items(const std::string& group, const std::string& field,
                            const std::vector<long long>& keys, int per) const override {
    const std::string g = joinPath(scope_, group);
    const std::vector<long long>& all = keysOf(g);
    const std::string path = g + "/" + field;
    std::vector<hsize_t> dims;
    Handle d = open(path, dims);
    if (dims.size() != 2 || dims[0] != all.size() || dims[1] != hsize_t(per))
      fail("'" + path + "' has the wrong shape (" + std::to_string(per) +
           " values per item expected)");
    std::vector<hsize_t> coords;
    coords.reserve(2 * keys.size() * size_t(per));
    std::vector<long long> missing;
    for (long long k : keys) {
      const auto pos = std::lower_bound(all.begin(), all.end(), k);
      if (pos == all.end() || *pos != k) {
        missing.push_back(k);
        break;
      }
      for (int c = 0; c < per; ++c)
        coords.push_back(hsize_t(pos - all.begin())), coords.push_back(hsize_t(c));
    }
    const Comm& comm = Comm::world();
    // Every rank reaches the same verdict (a missing key means another model).
    missing = comm.allGather(missing);
    if (!missing.empty())
      fail("'" + g + "' has no item with id " + std::to_string(missing.front()) +
           ": the checkpoint is of another model");
    std::vector<double> rows(keys.size() * size_t(per));
    bool bad = false;
    if (!rows.empty()) {
      Handle space(H5Dget_space(d), H5Sclose);
      Handle mem(H5Screate_simple(1, std::array<hsize_t, 1>{hsize_t(rows.size())}.data(), nullptr),
                 H5Sclose);
      H5Sselect_elements(space, H5S_SELECT_SET, rows.size(), coords.data());
      bad = H5Dread(d, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, rows.data()) < 0;
    }
    if (comm.anyAll(bad)) fail("reading '" + path + "' failed (damaged file)");
    return rows;
  }

  int ranks() const override { return ranks_; }

 private:
  // Every dataset against its checksum (a flipped bit in a field is otherwise read as data):
  // the datasets are shared out among the ranks, each reads its own whole; every rank then
  // fails with the first mismatch found, naming the dataset.
  void verifyChecksums() const {
    std::vector<std::string> names;
    H5Ovisit(
        id_, H5_INDEX_NAME, H5_ITER_INC,
        [](hid_t, const char* name, const H5O_info_t* info, void* out) -> herr_t {
          if (info->type == H5O_TYPE_DATASET)
            static_cast<std::vector<std::string>*>(out)->push_back(name);
          return 0;
        },
        &names);
    const Comm& comm = Comm::world();
    std::string error;
    for (size_t k = 0; k < names.size() && error.empty(); ++k) {
      if (int(k % size_t(comm.size())) != comm.rank()) continue;
      error = checkDataset(names[k]);
    }
    error = comm.firstMessage(error);
    if (!error.empty()) fail(error);
  }
  std::string checkDataset(const std::string& path) const {
    Handle d(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!d.ok()) return "'" + path + "' cannot be opened (damaged file)";
    if (H5Aexists(d, kChecksum) <= 0) return "'" + path + "' has no checksum (damaged file)";
    uint64_t expected = 0;
    {
      Handle a(H5Aopen(d, kChecksum, H5P_DEFAULT), H5Aclose);
      if (!a.ok() || H5Aread(a, H5T_NATIVE_UINT64, &expected) < 0)
        return "the checksum of '" + path + "' cannot be read (damaged file)";
    }
    Handle type(H5Dget_type(d), H5Tclose);
    const H5T_class_t cls = H5Tget_class(type);
    if (H5Tget_size(type) != 8 || (cls != H5T_FLOAT && cls != H5T_INTEGER))
      return "'" + path + "' is not of 8-byte numbers (damaged file)";
    Handle space(H5Dget_space(d), H5Sclose);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    if (n < 0) return "'" + path + "' has no valid shape (damaged file)";
    std::vector<uint64_t> data(static_cast<size_t>(n));
    if (n > 0 && H5Dread(d, cls == H5T_FLOAT ? H5T_NATIVE_DOUBLE : H5T_NATIVE_LLONG, H5S_ALL,
                         H5S_ALL, H5P_DEFAULT, data.data()) < 0)
      return "reading '" + path + "' failed (damaged file)";
    uint64_t sum = 0;
    for (size_t k = 0; k < data.size(); ++k) sum += elementHash(k, &data[k]);
    if (sum != expected)
      return "dataset '" + path +
             "' does not match its checksum: its data is damaged (a changed "
             "bit); restart from another checkpoint";
    return "";
  }

  bool hasAttr(const std::string& group, const std::string& attr) const {
    if (group != "/" && !exists(id_, group)) return false;
    return H5Aexists_by_name(id_, group.c_str(), attr.c_str(), H5P_DEFAULT) > 0;
  }
  Handle open(const std::string& path, std::vector<hsize_t>& dims) const {
    if (!exists(id_, path)) fail("'" + path + "' is missing");
    Handle d(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!d.ok()) fail("'" + path + "' cannot be opened (damaged file)");
    Handle space(H5Dget_space(d), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space);
    if (rank < 0) fail("'" + path + "' has no valid shape (damaged file)");
    dims.assign(size_t(rank), 0);
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    return d;
  }
  const std::vector<long long>& keysOf(const std::string& g) const {
    auto it = keys_.find(g);
    if (it != keys_.end()) return it->second;
    std::vector<hsize_t> dims;
    const std::string path = g + "/keys";
    Handle d = open(path, dims);
    if (dims.size() != 1) fail("'" + path + "' is not a list");
    std::vector<long long> k(dims[0]);
    if (!k.empty() && H5Dread(d, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, k.data()) < 0)
      fail("reading '" + path + "' failed (damaged file)");
    if (!std::is_sorted(k.begin(), k.end())) fail("'" + path + "' is not sorted (damaged file)");
    return keys_.emplace(g, std::move(k)).first->second;
  }

  hid_t id_ = -1;
  int ranks_ = 1;
  mutable std::map<std::string, std::vector<long long>> keys_;
};

// ---------------------------------------------------------------- model fields -------

// Rows of `view` at `idx` (items of `per` consecutive entries each), as doubles.
template <class V>
std::vector<double> rowsOf(const V& view, const std::vector<int>& idx, int per) {
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), view);
  const int nc = componentsOf(view);
  std::vector<double> out;
  out.reserve(idx.size() * size_t(per * nc));
  for (int i : idx)
    for (int j = 0; j < per; ++j)
      for (int c = 0; c < nc; ++c) {
        const int r = i * per + j;
        if constexpr (V::rank == 1)
          out.push_back(double(h(r)));
        else
          out.push_back(double(h(r, c)));
      }
  return out;
}

template <class V>
void setRows(V& view, const std::vector<int>& idx, int per, const std::vector<double>& rows) {
  using T = typename V::non_const_value_type;
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), view);
  const int nc = componentsOf(view);
  size_t o = 0;
  for (int i : idx)
    for (int j = 0; j < per; ++j)
      for (int c = 0; c < nc; ++c) {
        const int r = i * per + j;
        if constexpr (V::rank == 1)
          h(r) = T(rows[o++]);
        else
          h(r, c) = T(rows[o++]);
      }
  Kokkos::deep_copy(view, h);
}

std::string fieldName(int k) {
  char b[16];
  std::snprintf(b, sizeof b, "field%02d", k);
  return b;
}

// Keys of items idx (per-point keys: gid * points + point).
std::vector<long long> keysOf(const GidView& gid, const std::vector<int>& idx, int per) {
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), gid);
  std::vector<long long> k;
  for (int i : idx)
    for (int j = 0; j < per; ++j) k.push_back((long long)h(i) * per + j);
  return k;
}

std::vector<int> range(int n) {
  std::vector<int> r(size_t(std::max(n, 0)));
  for (int i = 0; i < n; ++i) r[size_t(i)] = i;
  return r;
}

std::string joinNames(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

// The group name of element block b (block names may hold any character but '/').
std::string blockGroup(const ElementBlockData& E) {
  std::string n = E.name;
  std::replace(n.begin(), n.end(), '/', '_');
  return "elements/" + n;
}

// FE items written by this rank: every element of a deformable block is on one rank; rigid
// blocks are held whole by every rank and written by rank 0.
std::vector<int> writtenElements(const ElementBlockData& E) {
  if (E.body >= 0 && !Comm::world().root()) return {};
  return range(E.numElements());
}

// Every per-element and per-point field of block E (the elements this rank holds) from group g.
void readBlock(const StateReader& r, ElementBlockData& E, const std::string& g) {
  const std::vector<int> held = range(E.numElements());
  const int per = E.pointsPerElement();
  const std::vector<long long> ek = keysOf(E.gid, held, 1), qk = keysOf(E.gid, held, per);
  int k = 0;
  E.forEachElementField([&](auto& v) {
    using V = std::decay_t<decltype(v)>;
    const int f = k++;
    if constexpr (!std::is_same_v<V, Int2DView>)
      setRows(v, held, 1, r.items(g, fieldName(f), ek, componentsOf(v)));
  });
  k = 0;
  E.forEachPointField([&](auto& v) {
    setRows(v, held, per, r.items(g + "/points", fieldName(k++), qk, componentsOf(v)));
  });
}

}  // namespace

void StateReader::fail(const std::string& what) const {
  throw InputError("checkpoint '" + file_ + "': " + what);
}

CheckpointFile::CheckpointFile(const std::string& file) : w_(std::make_unique<H5Writer>(file)) {}
CheckpointFile::~CheckpointFile() = default;
StateWriter& CheckpointFile::writer() {
  return *w_;
}
void CheckpointFile::finish() {
  static_cast<H5Writer&>(*w_).finish();
}

std::unique_ptr<StateReader> openCheckpoint(const std::string& file) {
  return std::make_unique<H5Reader>(file);
}

void saveModelState(StateWriter& w, Model& model) {
  w.setScope("model");
  w.text("parts", joinNames(model.partNames));
  // Particles: the owned ones, every field of forEachField, keyed by global id.
  auto& P = model.particles;
  const std::vector<int> owned = range(P.numOwned);
  const std::vector<long long> pk = keysOf(P.gid, owned, 1);
  int k = 0;
  P.forEachField([&](auto& v) {
    w.items("particles", fieldName(k++), pk, rowsOf(v, owned, 1), componentsOf(v));
  });
  // Where each particle is (rank, index): a restart on as many ranks puts it back there.
  std::vector<double> place;
  for (int i : owned) place.push_back(Comm::world().rank()), place.push_back(i);
  w.items("particles", "placement", pk, place, 2);
  // FE nodes: the counted copy of each.
  auto& N = model.nodes;
  std::vector<int> counted;
  if (N.count > 0) {
    auto c = Kokkos::create_mirror_view_and_copy(HostSpace(), N.counted);
    for (int i = 0; i < N.count; ++i)
      if (c(i)) counted.push_back(i);
  }
  const std::vector<long long> nk = keysOf(N.gid, counted, 1);
  k = 0;
  // (The component count is static, the same on a rank without nodes: the datasets' shapes
  // agree on every rank.)
  N.forEachField([&](auto& v) {
    w.items("nodes", fieldName(k++), nk, rowsOf(v, counted, 1), componentsOf(v));
  });
  // Element blocks: per-element views (not the connectivity: local node numbers, rebuilt from
  // the input), then per-point views keyed by gid * points + point.
  for (auto& E : model.elements) {
    const std::string g = blockGroup(E);
    const std::vector<int> mine = writtenElements(E);
    const int per = E.pointsPerElement();
    const std::vector<long long> ek = keysOf(E.gid, mine, 1), qk = keysOf(E.gid, mine, per);
    k = 0;
    E.forEachElementField([&](auto& v) {
      using V = std::decay_t<decltype(v)>;
      const int f = k++;
      if constexpr (!std::is_same_v<V, Int2DView>)
        w.items(g, fieldName(f), ek, rowsOf(v, mine, 1), componentsOf(v));
    });
    k = 0;
    E.forEachPointField([&](auto& v) {
      w.items(g + "/points", fieldName(k++), qk, rowsOf(v, mine, per), componentsOf(v));
    });
  }
  w.setScope("");
}

void loadModelState(const StateReader& r_, Model& model) {
  StateReader& r = const_cast<StateReader&>(r_);
  const Comm& comm = Comm::world();
  r.setScope("model");
  const std::string parts = r.text("parts");
  if (parts != joinNames(model.partNames)) {
    std::string list = parts;
    std::replace(list.begin(), list.end(), '\n', ' ');
    r.fail("written for the parts { " + list + "}, the input has { " + joinNames(model.partNames) +
           "}: another model");
  }
  auto checkCount = [&](const std::string& group, long long here, const std::string& what) {
    const long long there = r.count(group);
    if (there != here)
      r.fail("holds " + std::to_string(there) + " " + what + ", the model has " +
             std::to_string(here) + ": another model");
  };
  auto& P = model.particles;
  const std::vector<int> owned = range(P.numOwned);
  checkCount("particles", comm.sumAll((long long)P.numOwned), "particles");
  const std::vector<long long> pk = keysOf(P.gid, owned, 1);
  // The part of every particle must agree (checked before anything is overwritten).
  {
    const std::vector<double> before = rowsOf(P.part, owned, 1);
    int k = 0, partField = -1;
    P.forEachField([&](auto& v) {
      if ((const void*)&v == (const void*)&P.part) partField = k;
      ++k;
    });
    const std::vector<double> there = r.items("particles", fieldName(partField), pk, 1);
    bool differ = there != before;
    if (comm.anyAll(differ))
      r.fail("particles belong to other parts than in the input: another model");
  }
  int k = 0;
  P.forEachField([&](auto& v) {
    setRows(v, owned, 1, r.items("particles", fieldName(k++), pk, componentsOf(v)));
  });

  auto& N = model.nodes;
  std::vector<int> counted;
  long long countedHere = 0;
  if (N.count > 0) {
    auto c = Kokkos::create_mirror_view_and_copy(HostSpace(), N.counted);
    for (int i = 0; i < N.count; ++i) countedHere += c(i) ? 1 : 0;
  }
  checkCount("nodes", comm.sumAll(countedHere), "FE nodes");
  // Every copy of a node reads its values (shared copies stay equal); `counted` says which copy
  // this decomposition counts, and is kept.
  const std::vector<int> all = range(N.count);
  const std::vector<long long> nk = keysOf(N.gid, all, 1);
  k = 0;
  N.forEachField([&](auto& v) {
    const int f = k++;
    if ((const void*)&v == (const void*)&N.counted) return;  // the same field on every rank
    const std::vector<double> rows = r.items("nodes", fieldName(f), nk, componentsOf(v));
    if (N.count > 0) setRows(v, all, 1, rows);
  });

  for (auto& E : model.elements) {
    const std::string g = blockGroup(E);
    const std::vector<int> mine = writtenElements(E);
    checkCount(g, comm.sumAll((long long)mine.size()), "elements in block '" + E.name + "'");
    readBlock(r, E, g);
  }
  r.setScope("");
}

void loadRelaxedState(const StateReader& r_, Model& model, const IntView& relaxed,
                      const std::vector<int>& parts, const std::vector<double>& rotation) {
  StateReader& r = const_cast<StateReader&>(r_);
  const Comm& comm = Comm::world();
  r.setScope("preload");
  if (!r.has("rotation")) r.fail("holds no pre-load state (it was not written by 'Write State')");
  const std::vector<double> there = r.values("rotation");
  bool same = there.size() == rotation.size();
  for (size_t k = 0; same && k < rotation.size(); ++k)
    same = std::fabs(there[k] - rotation[k]) <= 1e-12 * (1 + std::fabs(rotation[k]));
  if (!same) {
    std::ostringstream s;
    s << "was relaxed at omega " << (there.empty() ? 0.0 : there[0]) << " rad/ms";
    if (there.size() == 7)
      s << " about the axis (" << there[1] << ", " << there[2] << ", " << there[3] << ") through ("
        << there[4] << ", " << there[5] << ", " << there[6] << ")";
    s << "; this input's Preload asks omega " << rotation[0] << " rad/ms about (" << rotation[1]
      << ", " << rotation[2] << ", " << rotation[3] << ") through (" << rotation[4] << ", "
      << rotation[5] << ", " << rotation[6] << "): relax again ('Write State')";
    r.fail(s.str());
  }
  r.setScope("model");
  auto& N = model.nodes;
  int fx = -1, fx0 = -1, k = 0;
  N.forEachField([&](auto& v) {
    if ((const void*)&v == (const void*)&N.x) fx = k;
    if ((const void*)&v == (const void*)&N.x0) fx0 = k;
    ++k;
  });
  std::vector<int> idx;
  {
    auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), relaxed);
    for (int i = 0; i < N.count; ++i)
      if (h(i)) idx.push_back(i);
  }
  const std::vector<long long> nk = keysOf(N.gid, idx, 1);
  // The same mesh: every relaxed node at its reference position (to round-off of the mesh's
  // coordinates), checked on every rank before anything is overwritten.
  const std::vector<double> x0There = r.items("nodes", fieldName(fx0), nk, 3);
  const std::vector<double> x0Here = rowsOf(N.x0, idx, 1);
  std::string bad;
  for (size_t k2 = 0; k2 < x0Here.size() && bad.empty(); ++k2)
    if (std::fabs(x0There[k2] - x0Here[k2]) > 1e-9 * (1 + std::fabs(x0Here[k2]))) {
      std::ostringstream s;
      s << "node " << nk[k2 / 3] << " is at " << x0There[k2] << " (component " << k2 % 3 + 1
        << ") there and at " << x0Here[k2] << " in this mesh: written for another mesh";
      bad = s.str();
    }
  bad = comm.firstMessage(bad);
  if (!bad.empty()) r.fail(bad);
  setRows(N.x, idx, 1, r.items("nodes", fieldName(fx), nk, 3));
  for (auto& E : model.elements) {
    if (std::find(parts.begin(), parts.end(), E.part) == parts.end() || E.body >= 0) continue;
    const std::string g = blockGroup(E);
    if (r.count(g) == 0)
      r.fail("holds no element block '" + E.name + "': written for another model");
    readBlock(r, E, g);
  }
  r.setScope("");
}

void commitCheckpoint(const std::string& tmp, const std::string& file) {
  const Comm& comm = Comm::world();
  comm.barrier();  // every rank has closed the file
  std::string error;
  if (comm.root()) {
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
    if (ec) error = "cannot rename '" + tmp + "' to '" + file + "': " + ec.message();
  }
  error = comm.broadcast(error);
  if (!error.empty()) throw RunError("checkpoint: " + error);
}

std::string checkpointName(const std::string& dir, const std::string& prefix, long long step) {
  char b[32];
  std::snprintf(b, sizeof b, "%09lld", step);
  return (std::filesystem::path(dir) / (prefix + ".ckpt." + b + ".h5")).string();
}

std::map<long long, std::string> checkpointSeries(const std::string& dir,
                                                  const std::string& prefix) {
  std::map<long long, std::string> out;
  std::error_code ec;
  const std::string head = prefix + ".ckpt.";
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() <= head.size() + 3 || n.compare(0, head.size(), head) != 0 ||
        n.compare(n.size() - 3, 3, ".h5") != 0)
      continue;
    const std::string digits = n.substr(head.size(), n.size() - head.size() - 3);
    if (digits.empty() || !std::all_of(digits.begin(), digits.end(), ::isdigit)) continue;
    out[std::stoll(digits)] = e.path().string();
  }
  return out;
}

}  // namespace shrike
