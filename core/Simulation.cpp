#include "core/Simulation.hpp"

#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/Preload.hpp"
#include "core/Progress.hpp"
#include "core/Registry.hpp"
#include "core/comm/MpiExchange.hpp"
#include "core/comm/NodeExchange.hpp"
#include "core/io/Checkpoint.hpp"
#include "core/io/Exodus.hpp"
#include "core/io/Results.hpp"
#include "core/io/TimeHistory.hpp"

namespace shrike {

namespace {
constexpr const char* kSectionKind = "Section";

Spec meshSpec() {
  Spec s("The Exodus II mesh the parts refer to by block name.");
  s.string("File", "",
           "Exodus II mesh file (relative paths are relative to the input file); empty when "
           "every part generates its own items");
  return s;
}

Spec timeSpec() {
  Spec s("Time integration: one central-difference integrator for all items.");
  s.realRequired("End Time", "ms", "simulated time at which the run ends").positive();
  s.real("Max Time Step", 1e30, "ms", "upper bound on the time step").positive();
  s.real("Min Time Step", 1e-12, "ms",
         "the run stops with an error when the stable step falls below this")
      .nonNegative();
  s.real("Time Step Scale", 1.0, "",
         "factor on the smallest component step (each component applies its own CFL number)")
      .min(0, true)
      .max(1);
  s.integer("Max Steps", -1, "stop after this many steps (-1: no limit)").min(-1);
  return s;
}

Spec limitsSpec() {
  Spec s(
      "Limits that stop a run which has gone wrong (the run then writes a last frame and "
      "exits with code 2).");
  s.vec3("Bounding Box Lower Corner", {0, 0, 0}, "mm",
         "lower corner of the box every active particle and every node must stay in; the box is "
         "off unless both corners are given");
  s.vec3("Bounding Box Upper Corner", {0, 0, 0}, "mm",
         "upper corner of that box (each component larger than the lower corner's)");
  return s;
}

Spec outputSpec() {
  Spec s("Results for ParaView (Exodus II), the time history (CSV) and the progress line.");
  s.string("Directory", "out", "directory for every output file (created when missing)");
  s.string("Prefix", "", "base name of the output files; empty: the input file's name");
  s.real("Interval", 0, "ms", "time between result frames; 0: 20 frames over the run")
      .nonNegative();
  s.real("History Interval", 0, "ms", "time between time-history rows; 0: every step")
      .nonNegative();
  s.real("Progress Interval", 10, "s", "wall-clock time between progress lines").positive();
  return s;
}

Spec checkpointSpec() {
  Spec s(
      "Checkpoints for restart (shrike INPUT.xml --restart FILE): one parallel HDF5 file "
      "<prefix>.ckpt.<step>.h5 per checkpoint, written under a temporary name and renamed, so "
      "a crash while writing keeps the earlier ones.");
  s.integer("Interval Steps", 0, "steps between checkpoints (0: none by step count)").min(0);
  s.real("Wall Interval", 0, "min", "wall-clock time between checkpoints (0: none by time)")
      .nonNegative();
  s.integer("Keep", 2, "the newest checkpoints kept; older ones are removed").min(1);
  s.boolean("On Signal", true,
            "on SIGTERM, SIGINT, SIGUSR1 or SIGUSR2 (a batch system's time limit or its warning "
            "ahead of it, Ctrl-C, mpirun passing a signal on): write a checkpoint and the last "
            "result frame at the end of the current step and stop with exit code 75; false: the "
            "signals keep their default action (the process ends at once)");
  s.real("Wall Time Limit", 0, "min",
         "elapsed wall-clock time (since shrike started, rank 0's clock) by which the run must "
         "have stopped: it writes a checkpoint and the last result frame and stops with exit "
         "code 75 at the end of the first step where the elapsed time plus a margin reaches "
         "the limit; margin = 2 x (the longest checkpoint write of this run + the longest "
         "step with its output), where before this run's first checkpoint the write is taken "
         "as 5 % of the limit; 0: no limit")
      .nonNegative();
  s.string("Directory", "", "directory of the checkpoints; empty: the output directory");
  return s;
}

// Set by the signal handler only (to the first signal of a run: a second one, also one that
// arrives while the checkpoint is written, changes nothing); the time loop reads it once per
// step.
volatile std::sig_atomic_t gSignal = 0;
extern "C" void onSignal(int sig) {
  if (gSignal == 0) gSignal = sig;
}

// The signals that stop a run cleanly: what batch systems and launchers send. Open MPI's
// mpirun forwards SIGUSR1 and SIGUSR2 to the ranks; on SIGTERM or SIGINT it sends the ranks
// SIGCONT, then SIGTERM and SIGKILL, each after odls_base_sigkill_timeout seconds (README,
// "Signals"). Slurm's srun sends SIGTERM to every rank, its --signal option SIGUSR1 or another
// signal ahead of the time limit.
constexpr int kStopSignals[] = {SIGTERM, SIGINT, SIGUSR1, SIGUSR2};

std::string signalName(int sig) {
  switch (sig) {
    case SIGTERM:
      return "SIGTERM";
    case SIGINT:
      return "SIGINT";
    case SIGUSR1:
      return "SIGUSR1";
    case SIGUSR2:
      return "SIGUSR2";
    default:
      return "signal " + std::to_string(sig);
  }
}
}  // namespace

// The handlers of kStopSignals for the lifetime of a simulation (the previous ones restored
// after), installed when it is set up: a signal during the set-up stops the run after its
// first step.
class Simulation::SignalGuard {
 public:
  explicit SignalGuard(bool on) : on_(on) {
    if (!on_) return;
    gSignal = 0;
    struct sigaction a {};
    a.sa_handler = onSignal;
    sigemptyset(&a.sa_mask);
    a.sa_flags = SA_RESTART;
    for (size_t k = 0; k < std::size(kStopSignals); ++k) sigaction(kStopSignals[k], &a, &old_[k]);
  }
  // A run told to stop (a signal, the wall time limit) keeps ignoring the signals to its end:
  // one more (a batch system or a user repeating it) while MPI_Finalize runs would otherwise
  // end the rank by the default action, with 143 instead of 75.
  ~SignalGuard() {
    if (!on_) return;
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    const bool told = stopping_ || gSignal != 0;
    for (size_t k = 0; k < std::size(kStopSignals); ++k)
      sigaction(kStopSignals[k], told ? &ignore : &old_[k], nullptr);
  }
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;
  void stopping() { stopping_ = true; }

 private:
  bool on_, stopping_ = false;
  struct sigaction old_[std::size(kStopSignals)]{};
};

namespace {
// The checkpoint group of component k (names may hold any character but '/').
std::string componentScope(size_t k, std::string name) {
  std::replace(name.begin(), name.end(), '/', '_');
  char b[16];
  std::snprintf(b, sizeof b, "%02zu ", k);
  return "components/" + std::string(b) + name;
}
}  // namespace

bool registerSection(const std::string& name, const std::string& doc, std::function<Spec()> spec) {
  Registry::instance().add({kSectionKind, name, doc, std::move(spec)});
  return true;
}

Spec inputSpec() {
  Spec s("A Shrike run.");
  s.string("Title", "", "a title for the run, written to the outputs");
  s.sublist("Mesh", meshSpec());
  s.instances("Materials", "Material", "named materials, each selected by its Type");
  s.instances("Parts", "Part", "named parts: a mesh block or generated items, with a material");
  s.instances("Boundary Conditions", "Boundary Condition",
              "named boundary conditions, each selected by its Type");
  s.instances("Contacts", "Contact",
              "named contact interfaces between parts, each selected by its Type");
  s.instances("Monitors", "Monitor",
              "named monitors, each selected by its Type: time-history columns measured on "
              "the state (e.g. per-blade loads and deflections)");
  s.sublist("Time", timeSpec(), true);
  s.sublist("Output", outputSpec());
  s.sublist("Checkpoint", checkpointSpec());
  s.sublist("Limits", limitsSpec());
  s.sublist("Parallel", MpiExchange::spec());
  for (const auto& name : Registry::instance().names(kSectionKind))
    s.sublist(name, Registry::instance().find(kSectionKind, name)->spec());
  return s;
}

Params readInput(const std::string& file) {
  const Comm& comm = Comm::world();
  std::string text, error;
  if (comm.root()) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
      error = file + ": cannot open the input file";
    else if (std::filesystem::is_directory(file))
      error = file + ": is a directory, not an input file";
    else {
      std::ostringstream s;
      s << in.rdbuf();
      text = s.str();
    }
  }
  error = comm.broadcast(error);
  if (!error.empty()) throw InputError(error);
  text = comm.broadcast(text);
  return validate(parseXml(text, file), inputSpec(), file);
}

struct Simulation::Outputs {
  std::unique_ptr<Results> results;
  std::unique_ptr<TimeHistory> history;
  std::unique_ptr<Progress> progress;
  std::vector<std::string> globalNames;
  double interval = 0, historyInterval = 0, nextFrame = 0, nextHistory = 0;
  std::string writeError;  // the first failed write (a fault then writes nothing more)
  bool faulted = false;    // a non-finite global sum stopped the run (not checked again)
  long long lastFrameStep = -1, lastHistoryStep = -1;
  double lastFrameTime = -1e300;
  // Checkpoints.
  int checkpointSteps = 0, keep = 2;
  double checkpointWall = 0, wallLimit = 0;  // s
};

Simulation::Simulation(const std::string& inputFile, RunOptions options)
    : options_(std::move(options)), started_(std::chrono::steady_clock::now()) {
  model_.inputFile = inputFile;
  model_.input = readInput(inputFile);
  model_.scheduler = &scheduler_;
  const Params out = model_.input.sublist("Output");
  prefix_ = out.string("Prefix");
  if (prefix_.empty()) prefix_ = std::filesystem::path(inputFile).stem().string();
}

Simulation::~Simulation() = default;

std::string Simulation::resultsFile() const {
  const std::string dir = options_.outputDirectory.empty()
                              ? model_.input.sublist("Output").string("Directory")
                              : options_.outputDirectory;
  return (std::filesystem::path(dir) / (prefix_ + ".e")).string();
}
std::string Simulation::historyFile() const {
  return (std::filesystem::path(resultsFile()).parent_path() / (prefix_ + ".csv")).string();
}
std::string Simulation::checkpointDirectory() const {
  const std::string dir = model_.input.sublist("Checkpoint").string("Directory");
  if (!dir.empty()) return dir;
  const auto p = std::filesystem::path(resultsFile()).parent_path();
  return p.empty() ? "." : p.string();
}

void Simulation::setup() {
  const Comm& comm = Comm::world();
  const Params& in = model_.input;
  if (!options_.checkOnly && !signals_)
    signals_ = std::make_unique<SignalGuard>(in.sublist("Checkpoint").boolean("On Signal"));

  // Mesh: every rank reads it (the decomposition then chooses what each rank owns).
  std::string meshFile = in.sublist("Mesh").string("File");
  if (!meshFile.empty()) {
    std::filesystem::path p(meshFile);
    if (p.is_relative()) p = std::filesystem::path(model_.inputFile).parent_path() / p;
    std::string error;
    try {
      model_.mesh = readExodus(p.string());
      model_.meshFile = p.string();
    } catch (const InputError& e) {
      error = std::string(e.what()) + " (from " + in.file() + ": Shrike/Mesh/File)";
    }
    if (comm.anyAll(!error.empty())) throw InputError(error.empty() ? "mesh unreadable" : error);
  }

  const Params parts = in.sublist("Parts");
  if (parts.sublistNames().empty())
    in.fail("the input defines no parts: add a 'Parts' list with at least one part");
  // Parts built on other parts' items (converted particles) come last.
  std::vector<std::unique_ptr<Part>> later;
  for (const auto& name : parts.sublistNames()) {
    auto part = Factory<Part>::create(parts.sublist(name));
    if (part->buildsOnOtherParts())
      later.push_back(std::move(part));
    else
      part->build(model_);
  }
  for (const auto& part : later) part->build(model_);

  // The contacts, created before the decomposition: what they ask of it (prepare).
  const Params contacts = in.sublist("Contacts");
  std::vector<std::shared_ptr<ContactInterface>> contactList;
  for (const auto& name : contacts.sublistNames()) {
    contactList.push_back(Factory<ContactInterface>::create(contacts.sublist(name)));
    contactList.back()->prepare(model_);
  }

  // The monitors read what they measure while every rank holds the whole model.
  const Params monitors = in.sublist("Monitors");
  std::vector<std::shared_ptr<Monitor>> monitorList;
  for (const auto& name : monitors.sublistNames()) {
    monitorList.push_back(Factory<Monitor>::create(monitors.sublist(name)));
    monitorList.back()->prepare(model_);
  }

  // Parallel: every rank built every particle; RCB decides who owns which (theory.md §6).
  if (comm.size() > 1) {
    auto exchange = std::make_shared<MpiExchange>(MpiExchange::options(in.sublist("Parallel")));
    exchange->distribute(model_);
    scheduler_.setExchange(exchange);
    if (model_.nodes.count > 0) scheduler_.setNodeExchange(MpiNodeExchange::distribute(model_));
  }

  // Every rank sets a component up through the same stages, with what each declares combined
  // over the ranks before the next (core/Collective.hpp).
  auto setUp = [&](BoundaryCondition& bc) {
    Collective all;
    for (int k = 0; bc.setupStage(k, model_, all); ++k)
      if (all.declared()) model_.combine(all);
  };
  const Params bcs = in.sublist("Boundary Conditions");
  for (const auto& name : bcs.sublistNames()) {
    std::shared_ptr<BoundaryCondition> bc = Factory<BoundaryCondition>::create(bcs.sublist(name));
    setUp(*bc);
    scheduler_.add(bc);
  }

  for (const auto& c : contactList) {
    setUp(*c);
    scheduler_.add(c);
  }

  for (const auto& m : monitorList) {
    setUp(*m);
    scheduler_.add(m);
  }

  const Params time = in.sublist("Time");
  if (time.real("Min Time Step") > time.real("Max Time Step"))
    time.fail("'Min Time Step' = " + std::to_string(time.real("Min Time Step")) +
              " exceeds 'Max Time Step' = " + std::to_string(time.real("Max Time Step")) +
              ": the run could never take a step");
  scheduler_.setTimeStepLimits(time.real("Max Time Step"), time.real("Min Time Step"),
                               time.real("Time Step Scale"));
  const Params limits = in.sublist("Limits");
  const bool lower = limits.given("Bounding Box Lower Corner");
  const bool upper = limits.given("Bounding Box Upper Corner");
  if (lower != upper)
    limits.fail(std::string("'Bounding Box ") + (lower ? "Lower" : "Upper") +
                " Corner' is given without '" +
                (lower ? "Bounding Box Upper Corner" : "Bounding Box Lower Corner") +
                "': give both corners, or neither (no bounding box)");
  if (lower) {
    const auto lo = limits.vec3("Bounding Box Lower Corner");
    const auto hi = limits.vec3("Bounding Box Upper Corner");
    for (int d = 0; d < 3; ++d)
      if (!(lo[d] < hi[d]))
        limits.fail(
            "'Bounding Box Upper Corner' must be larger than 'Bounding Box Lower Corner' "
            "in every component; component " +
            std::to_string(d + 1) + " is " + std::to_string(hi[d]) +
            " <= " + std::to_string(lo[d]));
    scheduler_.setBoundingBox(lo, hi);
  }
  // The pre-load's parts and rotation, checked before anything runs (--check too).
  checkPreload(model_, PreloadOptions::read(in, model_.inputFile, ""), in.sublist("Preload"));
  if (options_.checkOnly) return;

  // Outputs: the directory must be writable before the run starts, not at its end.
  out_ = std::make_unique<Outputs>();
  const std::string results = resultsFile();
  const auto dir = std::filesystem::path(results).parent_path();
  std::string error;
  if (comm.root()) {
    std::error_code ec;
    if (!dir.empty()) std::filesystem::create_directories(dir, ec);
    if (!ec) std::filesystem::create_directories(checkpointDirectory(), ec);
    if (ec)
      error = "cannot create the output directory '" + dir.string() + "': " + ec.message();
    else {
      std::ofstream resolved(dir / (prefix_ + ".resolved.xml"));
      resolved << toXml(in);
      resolved.close();  // flushed now: a full disk shows here, not at the end of the run
      if (!resolved) error = "cannot write to the output directory '" + dir.string() + "'";
    }
  }
  error = comm.broadcast(error);
  if (!error.empty()) throw InputError(in.file() + ": Shrike/Output/Directory: " + error);

  const Params ck = in.sublist("Checkpoint");
  out_->checkpointSteps = ck.integer("Interval Steps");
  out_->checkpointWall = 60 * ck.real("Wall Interval");
  out_->keep = ck.integer("Keep");
  out_->wallLimit = 60 * ck.real("Wall Time Limit");
  const bool restart = !options_.restartFile.empty();
  if (restart) {
    restore(options_.restartFile);
  } else {
    // The pre-load stage (theory.md §4.5), when the input asks for one: the impact stage then
    // starts from the relaxed state.
    const auto outDir = std::filesystem::path(resultsFile()).parent_path().string();
    runPreload(model_, scheduler_, PreloadOptions::read(in, model_.inputFile, outDir),
               in.sublist("Preload"));
    scheduler_.initialise(model_);
  }
  const GlobalSums s = sums();
  for (const auto& c : TimeHistory::baseColumns())
    if (c != "time" && c != "dt" && c != "step") out_->globalNames.push_back(c);
  std::vector<std::string> extra;
  for (const auto& [n, v] : s.extra) extra.push_back(n), out_->globalNames.push_back(n);
  // Created on rank 0 only (after gathers): every rank learns whether that worked.
  std::string failed;
  try {
    // A restart continues the series: the frames and rows the checkpointed run had written
    // stay, later ones (of the interrupted continuation) go.
    out_->results =
        restart ? std::make_unique<Results>(results, model_, out_->globalNames, out_->lastFrameTime)
                : std::make_unique<Results>(results, model_, out_->globalNames);
  } catch (const RunError& e) {
    failed = e.what();
  }
  stopRunIfAny(failed);
  if (restart) {
    error.clear();
    if (comm.root()) {
      try {
        // A restart into a directory without the earlier history starts a new one.
        std::error_code ec;
        const bool append = std::filesystem::exists(historyFile(), ec);
        TimeHistory::truncateAfter(historyFile(), out_->lastHistoryStep, extra);
        out_->history = std::make_unique<TimeHistory>(historyFile(), extra, append);
      } catch (const std::exception& e) {
        error = e.what();
      }
    }
    error = comm.broadcast(error);
    if (!error.empty()) throw RunError(error);
  } else {
    try {
      if (comm.root()) out_->history = std::make_unique<TimeHistory>(historyFile(), extra, false);
    } catch (const RunError& e) {
      failed = e.what();
    }
    stopRunIfAny(failed);
  }
  const Params o = in.sublist("Output");
  const double end = time.real("End Time");
  out_->interval = o.real("Interval") > 0 ? o.real("Interval") : end / 20;
  out_->historyInterval = o.real("History Interval");
  out_->progress = std::make_unique<Progress>(end, o.real("Progress Interval"));
  // A restart continues where the checkpointed run was: its outputs of that step are written.
  if (!restart) output(true);
}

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

GlobalSums Simulation::sums() const {
  const Comm& comm = Comm::world();
  LocalSums l = scheduler_.localSums(model_);
  std::vector<ExactSum> v = {l.kinetic,     l.internal,    l.hourglass,   l.contact, l.external,
                             l.momentum[0], l.momentum[1], l.momentum[2], l.mass};
  for (const auto& [n, x] : l.extra) v.push_back(x);
  for (const auto& [k, x] : l.ratios) v.push_back(x);  // the ratios' denominators
  comm.sumAll(v);  // exact: the same bits on any number of ranks
  GlobalSums s;
  s.kinetic = v[0].value(), s.internal = v[1].value(), s.hourglass = v[2].value();
  s.contact = v[3].value(), s.external = v[4].value();
  s.momentum = {v[5].value(), v[6].value(), v[7].value()};
  s.mass = v[8].value();
  for (size_t k = 0; k < l.extra.size(); ++k)
    s.extra.emplace_back(l.extra[k].first, v[9 + k].value());
  for (size_t j = 0; j < l.ratios.size(); ++j) {
    const double den = v[9 + l.extra.size() + j].value();
    auto& x = s.extra[l.ratios[j].first].second;
    x = den != 0 ? x / den : 0.0;
  }
  // The columns that are maxima (LocalSums::maximum): the same count on every rank.
  std::vector<double> mx;
  for (const auto& [k, x] : l.maxima) mx.push_back(x);
  if (!mx.empty()) comm.maxAll(mx);
  for (size_t j = 0; j < mx.size(); ++j) s.extra[l.maxima[j].first].second = mx[j];
  s.particles = comm.sumAll(l.particles);
  return s;
}

void Simulation::output(bool force) {
  // `force` writes whatever was not yet written at this step (the first and the last state).
  const double t = model_.t.time;
  const long long step = model_.t.step;
  const double eps = 1e-9 * out_->interval;
  const bool history = step != out_->lastHistoryStep &&
                       (force || out_->historyInterval == 0 || t + eps >= out_->nextHistory);
  const bool frame = step != out_->lastFrameStep && (force || t + eps >= out_->nextFrame);
  if (!history && !frame) return;
  const GlobalSums s = sums();
  // Rank 0 writes; a failed write (full disk, ...) is agreed on by every rank and stops the run
  // at this step rather than losing data silently (or leaving the other ranks waiting).
  std::string failed;
  if (history) {
    try {
      if (out_->history) out_->history->write(model_.t, s);
    } catch (const RunError& e) {
      failed = e.what();
    }
    out_->lastHistoryStep = step;
    if (out_->historyInterval > 0)
      while (out_->nextHistory <= t + eps) out_->nextHistory += out_->historyInterval;
  }
  if (frame) {
    std::vector<double> g = {s.kinetic, s.internal,         s.hourglass,   s.contact,
                             s.total(), s.momentum[0],      s.momentum[1], s.momentum[2],
                             s.mass,    double(s.particles)};
    for (const auto& [n, v] : s.extra) g.push_back(v);
    try {
      out_->results->write(model_, g);
    } catch (const RunError& e) {
      if (failed.empty()) failed = e.what();
    }
    out_->lastFrameStep = step;
    out_->lastFrameTime = t;
    while (out_->nextFrame <= t + eps) out_->nextFrame += out_->interval;
  }
  failed = Comm::world().firstMessage(failed);
  if (!failed.empty()) {
    out_->writeError = failed;
    throw RunError(failed, true);
  }
  // A global sum that overflowed (a velocity of 1e300 gives a finite position but an infinite
  // kinetic energy) is a fault like a non-finite field: the row and frame are written, then the
  // run stops. The sums are the same on every rank, so every rank stops here.
  if (!out_->faulted) {
    std::vector<std::pair<std::string, double>> cols = {{"kinetic_energy", s.kinetic},
                                                        {"internal_energy", s.internal},
                                                        {"hourglass_energy", s.hourglass},
                                                        {"contact_energy", s.contact},
                                                        {"external_work", s.external},
                                                        {"momentum_x", s.momentum[0]},
                                                        {"momentum_y", s.momentum[1]},
                                                        {"momentum_z", s.momentum[2]},
                                                        {"mass", s.mass}};
    cols.insert(cols.end(), s.extra.begin(), s.extra.end());
    for (const auto& [name, v] : cols) {
      if (std::isfinite(v)) continue;
      std::ostringstream m;
      m << "the global sum '" << name << "' is " << v << " at step " << step << ", t = " << t
        << " ms (a value of the input far too large, such as an initial velocity, or a "
           "diverging state); history row and result frame written";
      out_->faulted = true;
      throw RunError(m.str(), true);
    }
  }
}

// A fault every rank agreed on (RunError::allRanks): write what the run has now, then let the
// error go on to main (exit code 2). A write that fails here is reported with the fault.
std::string Simulation::onFault() {
  std::string note;
  if (!out_) return note;
  if (!out_->writeError.empty()) {
    note =
        "; the last output could not be written (this write failed; earlier frames and rows "
        "are complete)";
  } else {
    try {
      output(true);
      note = "; last output frame and history row written at step " +
             std::to_string(model_.t.step) + " (" + resultsFile() + ", " + historyFile() + ")";
    } catch (const RunError& e) {
      note = std::string("; the last output could not be written: ") + e.what();
    }
  }
  note += writeFaultCheckpoint();
  return note;
}

// A fault writes a last checkpoint after the last output frame (every rank is here: the fault
// was agreed). The state may hold the non-finite value that stopped the run: it is for
// inspection and for a restart with changed input, not for continuing as it is.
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

long long Simulation::run() {
  const Comm& comm = Comm::world();
  const Params time = model_.input.sublist("Time");
  const double end = time.real("End Time");
  const int maxSteps = time.integer("Max Steps");
  long long steps = 0;
  const long long items = comm.sumAll((long long)model_.particles.numOwned);
  auto say = [&](const std::string& line) {
    if (comm.root() && !options_.quiet && !line.empty()) std::cout << line << std::endl;
  };
  say(out_->progress->update(model_.t.step, model_.t.time, model_.t.dt, items, true));
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  const auto wallStart = Clock::now();
  double nextWall = out_->checkpointWall;
  // Rank 0's measures for the wall time limit's margin (s): the longest step (with its output)
  // and the longest checkpoint write of this run (none yet: 5 % of the limit).
  double longestStep = 0, longestCheckpoint = -1;
  const double limit = out_->wallLimit;
  std::string stopped;  // the message of a stop before the end (said after the last frame)
  try {
    auto more = [&] {
      return model_.t.time < end * (1 - 1e-12) && (maxSteps < 0 || steps < maxSteps);
    };
    while (more()) {
      const auto stepStart = Clock::now();
      // Land exactly on the end time rather than overshooting it.
      if (model_.t.time + model_.t.dt > end) model_.t.dt = end - model_.t.time;
      scheduler_.step(model_);
      ++steps;
      output(false);
      say(out_->progress->update(model_.t.step, model_.t.time, model_.t.dt, items));
      longestStep = std::max(longestStep, since(stepStart));
      // Checkpoints: every N steps, every T of wall time (rank 0's clock), at a signal on any
      // rank, before the wall time limit (rank 0's clock); the ranks agree in one reduction.
      const double wall = since(wallStart);
      const double elapsed = since(started_);
      const double margin =
          2 * ((longestCheckpoint >= 0 ? longestCheckpoint : 0.05 * limit) + longestStep);
      std::vector<double> due = {
          double(gSignal), comm.root() && out_->checkpointWall > 0 && wall >= nextWall ? 1.0 : 0.0,
          comm.root() && limit > 0 && elapsed + margin >= limit ? 1.0 : 0.0};
      comm.maxAll(due);
      // A run that has just reached its end finishes instead (exit code 0).
      const int sig = int(due[0]);
      const bool stop = (sig != 0 || due[2] > 0) && more();
      const bool byStep = out_->checkpointSteps > 0 && model_.t.step % out_->checkpointSteps == 0;
      if (stop || byStep || due[1] > 0) {
        const auto writeStart = Clock::now();
        const std::string file = writeCheckpoint();
        longestCheckpoint = std::max(longestCheckpoint, since(writeStart));
        if (due[1] > 0) nextWall = wall + out_->checkpointWall;
        if (stop) {
          interrupted_ = true;
          if (signals_) signals_->stopping();
          std::ostringstream m;
          m << "shrike: stopped by ";
          if (sig != 0)
            m << signalName(sig);
          else
            m << "the wall time limit (Checkpoint/Wall Time Limit = " << limit / 60 << " min; "
              << elapsed << " s elapsed, " << margin << " s kept for the checkpoint)";
          m << " at step " << model_.t.step << ", time " << model_.t.time << " ms: checkpoint "
            << file << " and the last result frame written; continue with --restart " << file
            << " (exit code " << kExitInterrupted << ")";
          stopped = m.str();
          break;
        }
      }
    }
    output(true);
    // Said also with --quiet: the run did not reach its end.
    if (!stopped.empty() && comm.root()) std::cout << stopped << std::endl;
  } catch (const RunError& e) {
    if (!e.allRanks()) throw;  // found on one rank only: main ends every rank
    throw RunError(e.what() + onFault(), true);
  }
  say(out_->progress->update(model_.t.step, model_.t.time, model_.t.dt, items, true));
  // Every rank's phase times: the smallest and largest next to rank 0's show the imbalance
  // (a rank waiting for another spends it in the next collective, often the halo).
  std::vector<double> tmin, tmax;
  scheduler_.timerRange(tmin, tmax);
  if (comm.root() && !options_.quiet) {
    const bool many = comm.size() > 1;
    std::cout << "\nphase timers (rank 0" << (many ? "; min and max over ranks" : "") << "):\n";
    double total = 0;
    for (const auto& t : scheduler_.timers()) total += t.seconds;
    size_t k = 0;
    for (const auto& t : scheduler_.timers()) {
      if (t.calls > 0) {
        std::printf("  %-12s %10.3f s  %5.1f %%  (%lld calls)", t.name.c_str(), t.seconds,
                    total > 0 ? 100 * t.seconds / total : 0.0, t.calls);
        if (many) std::printf("   min %9.3f s  max %9.3f s", tmin[k], tmax[k]);
        std::printf("\n");
      }
      ++k;
    }
    std::cout << "results: " << resultsFile() << "\nhistory: " << historyFile() << std::endl;
  }
  return steps;
}

}  // namespace shrike
