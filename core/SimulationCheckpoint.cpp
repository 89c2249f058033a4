// A simulation's checkpoints: writing one (periodic, wall-clock, signal, fault) and restoring
// the state of one after the model is built (docs/architecture.md "Checkpoint and restart").
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/SimulationOutputs.hpp"
#include "core/comm/MpiExchange.hpp"
#include "core/comm/NodeExchange.hpp"
#include "core/io/Checkpoint.hpp"

namespace shrike {

namespace {
// The checkpoint group of component k (names may hold any character but '/').
std::string componentScope(size_t k, std::string name) {
  std::replace(name.begin(), name.end(), '/', '_');
  char b[16];
  std::snprintf(b, sizeof b, "%02zu ", k);
  return "components/" + std::string(b) + name;
}
}  // namespace

std::string Simulation::writeCheckpoint() {
  const Comm& comm = Comm::world();
  const std::string dir = checkpointDirectory();
  const std::string file = checkpointName(dir, prefix_, model_.t.step);
  const std::string tmp = file + ".tmp";
  {
    CheckpointFile f(tmp);
    StateWriter& w = f.writer();
    w.text("input", toXml(model_.input));
    w.text("input file", model_.inputFile);
    w.values("time", {model_.t.time, model_.t.dt, model_.t.dtPrev, double(model_.t.step),
                      model_.t.dtStable});
    w.values("outputs", {out_->nextFrame, out_->nextHistory, double(out_->lastFrameStep),
                         double(out_->lastHistoryStep), out_->lastFrameTime});
    std::string names;
    for (const auto& c : scheduler_.components()) names += c->name() + "\n";
    w.text("components", names);
    saveModelState(w, model_);
    if (scheduler_.exchange()) {
      w.setScope("exchange");
      scheduler_.exchange()->saveState(w);
    }
    const auto& cs = scheduler_.components();
    for (size_t k = 0; k < cs.size(); ++k) {
      w.setScope(componentScope(k, cs[k]->name()));
      cs[k]->saveState(w, model_);
    }
    w.setScope("");
    f.finish();
  }
  commitCheckpoint(tmp, file);
  // Keep the newest K of this run's series; checkpoints after this step belong to a run that
  // was continued from an earlier one and are superseded.
  if (comm.root()) {
    auto series = checkpointSeries(dir, prefix_);
    std::vector<std::string> kept;
    for (const auto& [step, path] : series) {
      std::error_code ec;
      if (step > model_.t.step)
        std::filesystem::remove(path, ec);
      else
        kept.push_back(path);
    }
    for (size_t k = 0; k + size_t(out_->keep) < kept.size(); ++k) {
      std::error_code ec;
      std::filesystem::remove(kept[k], ec);
    }
    // A temporary of the series left by a run killed while writing (SIGKILL, a crash) never
    // became a checkpoint: removed now that a complete one exists.
    std::error_code ec;
    const std::string head = prefix_ + ".ckpt.";
    std::vector<std::filesystem::path> stale;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
      const std::string n = e.path().filename().string();
      if (n.size() > head.size() + 7 && n.compare(0, head.size(), head) == 0 &&
          n.compare(n.size() - 7, 7, ".h5.tmp") == 0)
        stale.push_back(e.path());
    }
    for (const auto& path : stale) std::filesystem::remove(path, ec);
  }
  return file;
}

void Simulation::restore(const std::string& file) {
  auto r = openCheckpoint(file);
  std::string names;
  for (const auto& c : scheduler_.components()) names += c->name() + "\n";
  if (r->text("components") != names) {
    std::string a = r->text("components"), b = names;
    std::replace(a.begin(), a.end(), '\n', ';'), std::replace(b.begin(), b.end(), '\n', ';');
    r->fail("written by a run with the components '" + a + "', the input makes '" + b +
            "': another model");
  }
  loadModelState(*r, model_);
  const auto& cs = scheduler_.components();
  for (size_t k = 0; k < cs.size(); ++k) {
    r->setScope(componentScope(k, cs[k]->name()));
    cs[k]->loadState(*r, model_);
  }
  r->setScope("");
  // On as many ranks as wrote it: every particle back on its rank and at its index, the
  // exchange's regions as they were; the continued run is then the uninterrupted one, bitwise.
  // On another number of ranks the next rebuild migrates the particles where they belong.
  const Comm& comm = Comm::world();
  const bool exact = r->ranks() == comm.size();
  if (exact) {
    auto& P = model_.particles;
    auto placement = [&] {
      auto g = Kokkos::create_mirror_view_and_copy(HostSpace(), P.gid);
      std::vector<long long> keys(size_t(P.numOwned));
      for (int i = 0; i < P.numOwned; ++i) keys[size_t(i)] = g(i);
      r->setScope("model");
      const std::vector<double> v = r->items("particles", "placement", keys, 2);
      r->setScope("");
      return v;
    };
    std::vector<double> v = placement();
    std::vector<int> dest(size_t(P.numOwned));
    for (int i = 0; i < P.numOwned; ++i) dest[size_t(i)] = int(v[2 * size_t(i)]);
    scheduler_.placeParticles(model_, dest);
    v = placement();
    IntView perm("restart.perm", size_t(P.numOwned));
    auto hp = Kokkos::create_mirror_view(perm);
    std::vector<char> seen(size_t(P.numOwned), 0);
    bool bad = false;
    for (int i = 0; i < P.numOwned && !bad; ++i) {
      const int at = int(v[2 * size_t(i) + 1]);
      bad = at < 0 || at >= P.numOwned || seen[size_t(at)] || int(v[2 * size_t(i)]) != comm.rank();
      if (!bad) seen[size_t(at)] = 1, hp(at) = i;
    }
    if (comm.anyAll(bad)) r->fail("malformed particle placement (damaged file)");
    Kokkos::deep_copy(perm, hp);
    P.permuteOwned(perm);
    if (scheduler_.exchange()) {
      r->setScope("exchange");
      scheduler_.exchange()->loadState(*r);
      r->setScope("");
    }
  }
  const auto t = r->values("time");
  const auto o = r->values("outputs");
  if (t.size() != 5 || o.size() != 5) r->fail("malformed time-loop state");
  model_.t.time = t[0], model_.t.dt = t[1], model_.t.dtPrev = t[2], model_.t.step = (long long)t[3];
  model_.t.dtStable = t[4];
  out_->nextFrame = o[0], out_->nextHistory = o[1];
  out_->lastFrameStep = (long long)o[2], out_->lastHistoryStep = (long long)o[3];
  out_->lastFrameTime = o[4];
  scheduler_.restarted(exact);
  if (Comm::world().root() && !options_.quiet)
    std::cout << "restart from " << file << ": step " << model_.t.step << ", time " << model_.t.time
              << " ms" << std::endl;
}

std::string Simulation::writeFaultCheckpoint() {
  // Not after a failed write (a full disk or a file-size limit): the checkpoint would fail the
  // same way, and a parallel HDF5 write that fails mid-file leaves MPI-IO in a state that
  // crashes at MPI_Finalize (seen with Open MPI's ompio under a file-size limit).
  if (out_ && !out_->writeError.empty())
    return "; no last checkpoint (the output could not be written)";
  try {
    return "; last checkpoint " + writeCheckpoint();
  } catch (const std::exception& e) {
    return std::string("; the last checkpoint could not be written: ") + e.what();
  }
}

}  // namespace shrike
