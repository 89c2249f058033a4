// shrike INPUT.xml [--check] [--output DIR] [--quiet] [--restart FILE] | --parameters [--markdown]
//        | --version
// Exit codes: 0 success, 1 bad input (also a missing, corrupt or foreign checkpoint), 2 the run
// failed, 3 internal error, 64 bad command line, 75 stopped by a signal (SIGTERM, SIGINT,
// SIGUSR1, SIGUSR2) or before Checkpoint/Wall Time Limit after writing a checkpoint (continue
// with --restart).
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/ParameterDoc.hpp"
#include "core/Simulation.hpp"
#include "core/Version.hpp"
#include "core/io/LsDynaImport.hpp"

namespace {
void usage(std::FILE* f) {
  std::fprintf(
      f,
      "usage: shrike INPUT.xml|DECK.k [--check] [--output DIR] [--quiet] [--restart FILE]\n"
      "              [--ignore-unknown]\n"
      "       shrike --parameters [--markdown]\n"
      "       shrike --version\n"
      "  --check       validate the input and the mesh, build the model, do not run\n"
      "  --output DIR  write the outputs to DIR (overrides Output/Directory)\n"
      "  --quiet       no progress lines\n"
      "  --restart FILE  continue the run from checkpoint FILE (appends to the outputs)\n"
      "  --parameters  print every component and parameter (--markdown: as Markdown)\n"
      "  DECK.k        an LS-DYNA keyword deck (.k, .key, .dyn, .kw): imported to\n"
      "                DIR/<name>.xml and .e (DIR: --output, or out), then run\n"
      "  --ignore-unknown  keywords the importer does not know are warnings, not errors\n");
}
}  // namespace

int main(int argc, char** argv) {
  shrike::Session session(argc, argv);
  const shrike::Comm& comm = shrike::Comm::world();
  std::string input;
  shrike::RunOptions opt;
  bool parameters = false, markdown = false, ignoreUnknown = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--check")
      opt.checkOnly = true;
    else if (a == "--quiet" || a == "-q")
      opt.quiet = true;
    else if (a == "--parameters")
      parameters = true;
    else if (a == "--markdown")
      markdown = true;
    else if (a == "--ignore-unknown")
      ignoreUnknown = true;
    else if (a == "--version") {
      if (comm.root()) std::printf("shrike %s\n", shrike::kVersion);
      return 0;
    } else if (a == "--help" || a == "-h") {
      if (comm.root()) usage(stdout);
      return 0;
    } else if (a == "--output" && i + 1 < argc)
      opt.outputDirectory = argv[++i];
    else if (a == "--restart" && i + 1 < argc)
      opt.restartFile = argv[++i];
    else if (!a.empty() && a[0] == '-') {
      if (comm.root())
        std::fprintf(stderr, "shrike: unknown option '%s'\n", a.c_str()), usage(stderr);
      return 64;
    } else if (input.empty())
      input = a;
    else {
      if (comm.root()) std::fprintf(stderr, "shrike: more than one input file given\n");
      return 64;
    }
  }
  if (parameters) {
    if (comm.root()) std::cout << shrike::parameterReference(markdown);
    return 0;
  }
  if (input.empty()) {
    if (comm.root()) usage(stderr);
    return 64;
  }
  if (shrike::isKeywordDeck(input)) {
    // The deck becomes a Shrike input and mesh on rank 0; every rank then reads those.
    std::string xml, error;
    if (comm.root()) {
      try {
        const std::string dir = opt.outputDirectory.empty() ? "out" : opt.outputDirectory;
        xml = shrike::writeImportedDeck(
            input, dir + "/imported/" + std::filesystem::path(input).stem().string(),
            ignoreUnknown);
        std::printf("%s: imported to %s\n", input.c_str(), xml.c_str());
      } catch (const std::exception& e) {
        error = e.what();
      }
    }
    if (comm.anyAll(!error.empty())) {
      if (comm.root()) std::fprintf(stderr, "shrike: input error: %s\n", error.c_str());
      return 1;
    }
    input = comm.broadcast(xml);
  }
  try {
    shrike::Simulation sim(input, opt);
    sim.setup();
    if (opt.checkOnly) {
      const long long n = comm.sumAll((long long)sim.model().particles.numOwned);
      if (comm.root())
        std::printf("%s: input and mesh are valid: %zu part(s), %lld particle(s)\n", input.c_str(),
                    sim.model().partNames.size(), n);
      return 0;
    }
    sim.run();
    if (sim.interrupted()) {
      // Everything is written; a launcher that is ending the job must not keep the ranks in
      // MPI_Finalize until it kills them (Session::finalizeWithin).
      session.finalizeWithin(0.5, shrike::kExitInterrupted);
      return shrike::kExitInterrupted;
    }
  } catch (const shrike::InputError& e) {
    // Input errors are found identically on every rank: report once, exit cleanly.
    if (comm.root()) std::fprintf(stderr, "shrike: input error: %s\n", e.what());
    return 1;
  } catch (const shrike::RunError& e) {
    // A fault the ranks agreed on (NaN, bounding box, time step, failed write): every rank is
    // here, rank 0 reports it, all exit cleanly. Otherwise only this rank knows: end them all.
    if (e.allRanks()) {
      if (comm.root()) std::fprintf(stderr, "shrike: run stopped: %s\n", e.what());
      return 2;
    }
    std::fprintf(stderr, "shrike: run stopped (rank %d): %s\n", comm.rank(), e.what());
    if (comm.size() > 1) shrike::abortAll(2);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shrike: internal error (rank %d): %s\n", comm.rank(), e.what());
    if (comm.size() > 1) shrike::abortAll(3);
    return 3;
  }
  return 0;
}
