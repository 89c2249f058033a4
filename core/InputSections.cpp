#include "core/InputSections.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/Registry.hpp"
#include "core/comm/MpiExchange.hpp"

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

}  // namespace shrike
