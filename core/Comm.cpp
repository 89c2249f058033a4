#include "core/Comm.hpp"

#include <mpi.h>

#include <Kokkos_Core.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "core/Error.hpp"

namespace shrike {

namespace {
// The communicator a Comm stands for.
MPI_Comm handle(const Comm& c) {
  return *static_cast<MPI_Comm*>(c.raw());
}
int soloDepth = 0;  // open SoloScopes
}  // namespace

Comm::Comm(bool solo) : solo_(solo) {
  MPI_Comm_rank(handle(*this), &rank_);
  MPI_Comm_size(handle(*this), &size_);
}

Comm& Comm::world() {
  static Comm all(false);
  if (soloDepth > 0) {
    static Comm self(true);
    return self;
  }
  return all;
}

SoloScope::SoloScope() {
  ++soloDepth;
}
SoloScope::~SoloScope() {
  --soloDepth;
}

double Comm::minAll(double v) const {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MIN, handle(*this));
  return v;
}
double Comm::maxAll(double v) const {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MAX, handle(*this));
  return v;
}
double Comm::sumAll(double v) const {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_SUM, handle(*this));
  return v;
}
long long Comm::sumAll(long long v) const {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_LONG_LONG, MPI_SUM, handle(*this));
  return v;
}
long long Comm::maxAll(long long v) const {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_LONG_LONG, MPI_MAX, handle(*this));
  return v;
}
void Comm::sumAll(std::vector<double>& v) const {
  if (!v.empty())
    MPI_Allreduce(MPI_IN_PLACE, v.data(), int(v.size()), MPI_DOUBLE, MPI_SUM, handle(*this));
}
void Comm::maxAll(std::vector<double>& v) const {
  if (!v.empty())
    MPI_Allreduce(MPI_IN_PLACE, v.data(), int(v.size()), MPI_DOUBLE, MPI_MAX, handle(*this));
}
void Comm::sumAll(std::vector<ExactSum>& v) const {
  if (v.empty()) return;
  // Integer addition is associative: MPI may add the words in any order.
  std::vector<long long> words(v.size() * ExactSum::kWords);
  for (size_t k = 0; k < v.size(); ++k) {
    v[k].normalise();
    for (int j = 0; j < ExactSum::kWords; ++j) words[k * ExactSum::kWords + size_t(j)] = v[k].w[j];
  }
  if (size_ > 1)
    MPI_Allreduce(MPI_IN_PLACE, words.data(), int(words.size()), MPI_LONG_LONG, MPI_SUM,
                  handle(*this));
  for (size_t k = 0; k < v.size(); ++k) {
    for (int j = 0; j < ExactSum::kWords; ++j) v[k].w[j] = words[k * ExactSum::kWords + size_t(j)];
    v[k].normalise();
  }
}
bool Comm::anyAll(bool v) const {
  int i = v ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &i, 1, MPI_INT, MPI_MAX, handle(*this));
  return i != 0;
}
void Comm::barrier() const {
  MPI_Barrier(handle(*this));
}

std::string Comm::broadcast(const std::string& s, int root) const {
  long long n = (long long)s.size();
  MPI_Bcast(&n, 1, MPI_LONG_LONG, root, handle(*this));
  std::string out = rank_ == root ? s : std::string(size_t(n), '\0');
  if (n > 0) MPI_Bcast(out.data(), int(n), MPI_CHAR, root, handle(*this));
  return out;
}

std::string Comm::firstMessage(const std::string& s) const {
  int from = s.empty() ? size_ : rank_;
  MPI_Allreduce(MPI_IN_PLACE, &from, 1, MPI_INT, MPI_MIN, handle(*this));
  if (from == size_) return std::string();
  return broadcast(s, from);
}

namespace {
template <class T>
std::vector<T> gatherImpl(MPI_Comm comm, const std::vector<T>& v, int root, MPI_Datatype type,
                          int rank, int size) {
  int n = int(v.size());
  std::vector<int> counts(size), displs(size);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, root, comm);
  std::vector<T> out;
  if (rank == root) {
    int total = 0;
    for (int r = 0; r < size; ++r) displs[r] = total, total += counts[r];
    out.resize(size_t(total));
  }
  MPI_Gatherv(v.data(), n, type, out.data(), counts.data(), displs.data(), type, root, comm);
  return out;
}
template <class T>
std::vector<T> allGatherImpl(MPI_Comm comm, const std::vector<T>& v, MPI_Datatype type, int size) {
  int n = int(v.size());
  std::vector<int> counts(size), displs(size);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  int total = 0;
  for (int r = 0; r < size; ++r) displs[r] = total, total += counts[r];
  std::vector<T> out(static_cast<size_t>(total));
  MPI_Allgatherv(v.data(), n, type, out.data(), counts.data(), displs.data(), type, comm);
  return out;
}
}  // namespace

std::vector<double> Comm::allGather(const std::vector<double>& v) const {
  return allGatherImpl(handle(*this), v, MPI_DOUBLE, size_);
}
std::vector<long long> Comm::allGather(const std::vector<long long>& v) const {
  return allGatherImpl(handle(*this), v, MPI_LONG_LONG, size_);
}
std::vector<int> Comm::allGather(const std::vector<int>& v) const {
  return allGatherImpl(handle(*this), v, MPI_INT, size_);
}

std::vector<double> Comm::gather(const std::vector<double>& v, int root) const {
  return gatherImpl(handle(*this), v, root, MPI_DOUBLE, rank_, size_);
}
std::vector<long long> Comm::gather(const std::vector<long long>& v, int root) const {
  return gatherImpl(handle(*this), v, root, MPI_LONG_LONG, rank_, size_);
}
std::vector<int> Comm::gather(const std::vector<int>& v, int root) const {
  return gatherImpl(handle(*this), v, root, MPI_INT, rank_, size_);
}

void* Comm::raw() const {
  static MPI_Comm all = MPI_COMM_WORLD, self = MPI_COMM_SELF;
  return solo_ ? &self : &all;
}

void stopRunIfAny(const std::string& message) {
  const std::string m = Comm::world().firstMessage(message);
  if (!m.empty()) throw RunError(m, true);
}

void abortAll(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();
}

Session::Session(int& argc, char**& argv) {
  // Open MPI's shared-memory transport copies a message above its eager limit with a system call
  // reading the sender's memory (CMA); on the virtual machine of docs/performance.md that took
  // 90 us for a halo block of 80 kB, copying through the transport's shared buffers 40 us (1.5 %
  // of a step at 10k particles per rank). A setting of the user's (environment, mpirun --mca)
  // wins; other MPI libraries ignore the variable.
  setenv("OMPI_MCA_btl_vader_single_copy_mechanism", "none", /*overwrite=*/0);
  MPI_Init(&argc, &argv);
  Kokkos::initialize(argc, argv);
}

Session::~Session() {
  Kokkos::finalize();
  if (finalizeSeconds_ >= 0) {
    const auto seconds = std::chrono::duration<double>(finalizeSeconds_);
    const int code = finalizeCode_;
    std::thread([seconds, code] {
      std::this_thread::sleep_for(seconds);
      std::fflush(nullptr);
      std::_Exit(code);
    }).detach();
  }
  MPI_Finalize();
}

}  // namespace shrike
