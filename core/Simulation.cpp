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
#include "core/SimulationOutputs.hpp"
#include "core/StopSignals.hpp"

namespace shrike {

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
    signals_ = std::make_unique<StopSignals>(in.sublist("Checkpoint").boolean("On Signal"));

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
          double(StopSignals::received()),
          comm.root() && out_->checkpointWall > 0 && wall >= nextWall ? 1.0 : 0.0,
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
            m << StopSignals::name(sig);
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
