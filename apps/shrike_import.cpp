// shrike-import DECK.k -o PREFIX [--ignore-unknown] : writes PREFIX.xml (the Shrike input) and
// PREFIX.e (its mesh) from an LS-DYNA keyword deck, for reading, diffing and extending what was
// understood (core/io/LsDynaImport.hpp). Exit codes: 0 written, 1 bad deck, 64 bad command line.
#include <cstdio>
#include <string>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/io/LsDynaImport.hpp"

namespace {
void usage(std::FILE* f) {
  std::fprintf(f,
               "usage: shrike-import DECK.k -o PREFIX [--ignore-unknown]\n"
               "  writes PREFIX.xml and PREFIX.e; run them with: shrike PREFIX.xml\n"
               "  --ignore-unknown  keywords the importer does not know are warnings\n");
}
}  // namespace

int main(int argc, char** argv) {
  shrike::Session session(argc, argv);
  std::string deck, out;
  bool ignoreUnknown = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "-o" || a == "--output") && i + 1 < argc)
      out = argv[++i];
    else if (a == "--ignore-unknown")
      ignoreUnknown = true;
    else if (a == "--help" || a == "-h") {
      usage(stdout);
      return 0;
    } else if (deck.empty() && !a.empty() && a[0] != '-')
      deck = a;
    else {
      std::fprintf(stderr, "shrike-import: unexpected argument '%s'\n", a.c_str());
      usage(stderr);
      return 64;
    }
  }
  if (deck.empty() || out.empty()) {
    usage(stderr);
    return 64;
  }
  if (shrike::Comm::world().rank() != 0) return 0;
  try {
    const std::string xml = shrike::writeImportedDeck(deck, out, ignoreUnknown);
    std::printf("%s: wrote %s and %s.e\n", deck.c_str(), xml.c_str(), out.c_str());
  } catch (const shrike::InputError& e) {
    std::fprintf(stderr, "shrike-import: input error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shrike-import: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
