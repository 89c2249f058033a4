// The input file's top-level sections: core's own (Mesh, Time, Output, Checkpoint, Limits,
// Parallel, the lists of components) and the sections modules register (e.g. "SPH", "FE").
#pragma once

#include <functional>
#include <string>

#include "core/Parameters.hpp"

namespace shrike {

// The Spec of the whole input file: core's sections plus every registered "Section".
Spec inputSpec();

// Reads `file` on rank 0, broadcasts it, parses and validates it on every rank.
Params readInput(const std::string& file);

// Registers a top-level input section (e.g. "SPH") that a module reads.
bool registerSection(const std::string& name, const std::string& doc, std::function<Spec()> spec);

}  // namespace shrike
