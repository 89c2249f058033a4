// shrike-mesh SPEC.xml -o MESH.e : writes the Exodus II mesh that SPEC.xml describes.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/io/Exodus.hpp"
#include "core/meshgen/MeshGenerator.hpp"

int main(int argc, char** argv) {
  shrike::Session session(argc, argv);
  std::string spec, out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "-o" || a == "--output") && i + 1 < argc)
      out = argv[++i];
    else if (a == "--help" || a == "-h") {
      std::printf("usage: shrike-mesh SPEC.xml -o MESH.e\n");
      return 0;
    } else if (spec.empty() && a[0] != '-')
      spec = a;
    else {
      std::fprintf(stderr,
                   "shrike-mesh: unexpected argument '%s'\nusage: shrike-mesh SPEC.xml -o MESH.e\n",
                   a.c_str());
      return 64;
    }
  }
  if (spec.empty() || out.empty()) {
    std::fprintf(stderr, "usage: shrike-mesh SPEC.xml -o MESH.e\n");
    return 64;
  }
  if (shrike::Comm::world().rank() != 0) return 0;
  try {
    std::ifstream in(spec);
    if (!in) throw shrike::InputError(spec + ": cannot open the mesh spec");
    std::ostringstream s;
    s << in.rdbuf();
    const auto params =
        shrike::validate(shrike::parseXml(s.str(), spec), shrike::meshSpecFileSpec(), spec);
    const shrike::MeshData mesh = shrike::generateMesh(params);
    shrike::writeExodusMesh(out, mesh);
    std::printf("%s: %d nodes, %d elements in %zu blocks\n", out.c_str(), mesh.numNodes(),
                mesh.numElements(), mesh.blocks.size());
  } catch (const shrike::InputError& e) {
    std::fprintf(stderr, "shrike-mesh: input error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shrike-mesh: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
