// Exodus II mesh input and results output through the Exodus 6.02 C API. Reads classic and
// netCDF-4 files; writes classic (64-bit offset) files with 8-byte reals and 32-bit integers.
// Everything Exodus-specific (1-based numbering, library handles, error codes) stays in
// ExodusReader.cpp, ExodusWriter.cpp and their internal ExodusHeader (the checks before the
// library opens a file) and ExodusLibrary (what both share of the library), so the rest of the
// code only sees MeshData and shrike errors.
#pragma once

#include "core/MeshData.hpp"

#include <string>
#include <vector>

namespace shrike {

// Reads a whole mesh: coordinates (z = 0 for 2D files), node and element id maps, element blocks
// with names and attributes, node sets and side sets. Block types are matched case-insensitively:
// HEX/HEX8/HEXAHEDRON -> Hex8, SHELL/SHELL4/QUAD/QUAD4 -> Shell4, SPHERE/SPHERE1 -> Sphere; an
// empty block of another type is kept as an empty Hex8 block. Missing names read as
// "block_<id>", "nodeset_<id>", "sideset_<id>", "attribute_<k>"; missing id maps as 1..n. Every
// problem with the file (missing, not Exodus, truncated, inconsistent, unsupported element type)
// throws InputError naming the file and the offending item; a bad file never crashes the reader.
MeshData readExodus(const std::string& file);

// The nodal variables `names` of an Exodus file (one the run has read with readExodus) at time
// step `step` (1-based), in the file's node order. InputError naming the file and the variable
// when a name is not a nodal variable (listing those there are), the step does not exist or a
// value is not finite.
std::vector<std::vector<double>> readExodusNodalVariables(const std::string& file,
                                                          const std::vector<std::string>& names,
                                                          int step);
// The element variables `names` of element block `blockId` at time step `step` (1-based), in
// the block's element order. InputError naming the file, the block and the variable when a name
// is not an element variable (listing those there are), the block has no values of it (its
// truth table), the step does not exist or a value is not finite.
std::vector<std::vector<double>> readExodusElementVariables(const std::string& file, int blockId,
                                                            const std::vector<std::string>& names,
                                                            int step);
// Writes a mesh without results (the mesh generator's output). Throws RunError on any failure.
void writeExodusMesh(const std::string& file, const MeshData& mesh);

struct ExodusLayout {
  std::vector<std::string> nodal;    // nodal variable names, e.g. DISPLX, DISPLY, DISPLZ, VELX ...
  std::vector<std::string> element;  // element variable names (union over blocks)
  // [block][elemvar] 1 if that block has that variable; empty = all 1. Empty blocks get none.
  std::vector<std::vector<int>> truth;
  std::vector<std::string> global;  // global variable names
};

// A results file: the mesh once, then one time step per writeStep. Created on construction
// (clobbering an existing file); each step is flushed with ex_update so that a crash keeps every
// completed step; closed in the destructor. Every failure throws RunError naming the file and the
// operation. Values are in the mesh's node and element order.
class ExodusWriter {
 public:
  ExodusWriter(const std::string& file, const MeshData& mesh, const ExodusLayout& layout);
  // Continues the results in `file` (a restart): the file is rewritten with the same mesh and
  // layout and the time steps of the existing file up to time `keepUpTo` (netCDF cannot drop
  // the steps after it), then steps are appended. RunError when the existing file is missing
  // or holds another mesh or layout.
  ExodusWriter(const std::string& file, const MeshData& mesh, const ExodusLayout& layout,
               double keepUpTo);
  ~ExodusWriter();
  ExodusWriter(const ExodusWriter&) = delete;
  ExodusWriter& operator=(const ExodusWriter&) = delete;

  // nodal[var][node]; element[block][var][elem] (the vector of a variable whose truth is 0 may be
  // empty, and element may be empty when the layout has no element variables); global[var].
  // All sizes are checked before anything is written.
  void writeStep(double time, const std::vector<std::vector<double>>& nodal,
                 const std::vector<std::vector<std::vector<double>>>& element,
                 const std::vector<double>& global);
  int stepsWritten() const { return steps_; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  int handle_ = -1;  // Exodus file id
  int steps_ = 0;
  int numNodes_ = 0;
  std::vector<int> blockIds_;
  std::vector<int> blockElements_;
  std::vector<std::vector<int>> truth_;  // resolved: [block][elemvar], 0 for empty blocks
  size_t numNodal_ = 0, numElement_ = 0, numGlobal_ = 0;
};

}  // namespace shrike
