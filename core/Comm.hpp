// The only place where Shrike talks to MPI. Physics code sees Comm through the reductions the
// time loop does on its behalf and through the plan objects of core/ (halo, migration).
#pragma once

#include <string>
#include <vector>

#include "core/ExactSum.hpp"

namespace shrike {

class Comm {
 public:
  static Comm& world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }

  double minAll(double v) const;
  double maxAll(double v) const;
  double sumAll(double v) const;
  long long sumAll(long long v) const;
  long long maxAll(long long v) const;
  void sumAll(std::vector<double>& v) const;  // in place, element-wise
  void maxAll(std::vector<double>& v) const;  // in place, element-wise
  // Exact sums over ranks (core/ExactSum.hpp): the same bits whatever the number of ranks and
  // however the terms were split among them. In place, element-wise.
  void sumAll(std::vector<ExactSum>& v) const;
  bool anyAll(bool v) const;
  void barrier() const;

  // Root's string on every rank.
  std::string broadcast(const std::string& s, int root = 0) const;
  // The message of the lowest rank whose `s` is not empty, on every rank ("" when none is).
  std::string firstMessage(const std::string& s) const;
  // Every rank's items concatenated in rank order on root (empty elsewhere).
  std::vector<double> gather(const std::vector<double>& v, int root = 0) const;
  std::vector<long long> gather(const std::vector<long long>& v, int root = 0) const;
  std::vector<int> gather(const std::vector<int>& v, int root = 0) const;
  // Every rank's items concatenated in rank order, on every rank.
  std::vector<double> allGather(const std::vector<double>& v) const;
  std::vector<long long> allGather(const std::vector<long long>& v) const;
  std::vector<int> allGather(const std::vector<int>& v) const;

  void* raw() const;  // the MPI_Comm, for core/ code that hands it to Trilinos

 private:
  explicit Comm(bool solo);
  bool solo_ = false;  // this process alone (MPI_COMM_SELF)
  int rank_ = 0, size_ = 1;
};

// While one is alive, Comm::world() is this process alone (MPI_COMM_SELF): every rank can run a
// 1-rank model of its own, concurrently and without a collective. shrike-bench runs the 1-rank
// baseline of its efficiency measure so, in the processes and on the cores of the parallel run.
class SoloScope {
 public:
  SoloScope();
  ~SoloScope();
  SoloScope(const SoloScope&) = delete;
  SoloScope& operator=(const SoloScope&) = delete;
};

// A fault found on some ranks: every rank throws the same RunError (allRanks) when any rank's
// `message` is not empty (the lowest such rank's message); collective, so call it on every rank.
void stopRunIfAny(const std::string& message);

// Ends every rank (an error found on one rank only).
[[noreturn]] void abortAll(int code);

// MPI and Kokkos for the lifetime of a program.
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  // The process ends with `code` if MPI_Finalize has not returned `seconds` after it was
  // called. For a run stopped by a signal, all written: when mpirun itself was told to end
  // (SIGTERM, SIGINT), Open MPI 4.1 tears the job down and MPI_Finalize never returns; the
  // ranks would wait in it for mpirun's SIGKILL.
  void finalizeWithin(double seconds, int code) {
    finalizeSeconds_ = seconds, finalizeCode_ = code;
  }

 private:
  double finalizeSeconds_ = -1;
  int finalizeCode_ = 0;
};

}  // namespace shrike
