// Checkpoints for restart (docs/architecture.md, "Checkpoint and restart"): one parallel HDF5
// file per checkpoint, in which every rank writes its own items by global id, so that a run
// can be continued on any number of ranks. HDF5 stays in Checkpoint.cpp: this header only
// declares what components see (StateWriter, StateReader) and the model-level calls.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/Views.hpp"

namespace shrike {

struct Model;

// What a component (and core) writes. Names are paths ("rigid bodies/brick/com") below the
// current scope. Every call is collective: every rank calls it with the same name, in the
// same order.
class StateWriter {
 public:
  virtual ~StateWriter() = default;
  // Values that are the same on every rank (rank 0's copy is written).
  virtual void values(const std::string& name, const std::vector<double>& v) = 0;
  // Values each rank holds for itself (partial sums such as a rank's share of an energy): one
  // row per rank; every rank gives the same count.
  virtual void rankValues(const std::string& name, const std::vector<double>& v) = 0;
  // A string that is the same on every rank (an attribute).
  virtual void text(const std::string& name, const std::string& s) = 0;
  // Distributed items: this rank's items with their keys (global ids, unique over all ranks),
  // `per` values each, row-major. The file holds one row per key, in key order; the keys of a
  // group are written once (with its first field) and the group's other fields must give the
  // same keys.
  virtual void items(const std::string& group, const std::string& field,
                     const std::vector<long long>& keys, const std::vector<double>& rows,
                     int per) = 0;
  // Values each rank holds a part of, written as every rank's one after another in rank order
  // (read back whole on every rank by StateReader::values).
  void gathered(const std::string& name, const std::vector<double>& mine);
  void setScope(const std::string& scope) { scope_ = scope; }

 protected:
  std::string scope_;
};

// What a component reads back. Any missing or malformed entry throws InputError naming the
// checkpoint file and the entry.
class StateReader {
 public:
  virtual ~StateReader() = default;
  virtual bool has(const std::string& name) const = 0;
  virtual std::vector<double> values(const std::string& name) const = 0;
  // This rank's row when the checkpoint was written on as many ranks as now; otherwise rank 0
  // gets the sum over the written ranks and every other rank zeros, so that sums over ranks
  // (energies, impulses) are kept.
  virtual std::vector<double> rankValues(const std::string& name) const = 0;
  virtual std::string text(const std::string& name) const = 0;
  // The rows of the given keys (each must be in the group), `per` values each.
  virtual std::vector<double> items(const std::string& group, const std::string& field,
                                    const std::vector<long long>& keys, int per) const = 0;
  // The number of keys of a group (0 when the group is absent).
  virtual long long count(const std::string& group) const = 0;
  // The sum over the ranks of each rank's `mine` (the items the model holds, against count()).
  long long totalOverRanks(long long mine) const;
  // The number of ranks that wrote the file.
  virtual int ranks() const = 0;
  const std::string& file() const { return file_; }
  void setScope(const std::string& scope) { scope_ = scope; }
  // An InputError naming the file and the entry.
  [[noreturn]] void fail(const std::string& what) const;

 protected:
  std::string file_, scope_;
};

// A new checkpoint at `file` (collective; the file is created or truncated). It is complete
// once `finish` returned on every rank.
class CheckpointFile {
 public:
  explicit CheckpointFile(const std::string& file);
  ~CheckpointFile();
  StateWriter& writer();
  void finish();

 private:
  std::unique_ptr<StateWriter> w_;
};

// Opens a checkpoint for reading (collective). InputError when it is missing, not HDF5, not a
// Shrike checkpoint, of another format version, or when a dataset does not match its checksum
// (every dataset is verified here, naming the damaged one).
std::unique_ptr<StateReader> openCheckpoint(const std::string& file);

// Every field of the particles (ParticleSet::forEachField), the FE nodes (NodeData), and the
// element blocks' per-element and per-point views, by global id, plus the part names.
void saveModelState(StateWriter& w, Model& model);
// The same, read back into the model built from the same input: InputError when the
// checkpoint is of another model (part names, particle, node or element counts).
void loadModelState(const StateReader& r, Model& model);
// The relaxed state of a pre-load (core/Preload.hpp) from a checkpoint written after one: the
// positions of the nodes marked in `relaxed` and every field of the element blocks of the parts
// `parts`, by global id, on any number of ranks. InputError naming the file when it holds no
// pre-load, when it was relaxed at another rotation (omega, axis, center: `rotation`), or when
// those nodes or elements are not in it or have other reference positions (another mesh).
void loadRelaxedState(const StateReader& r, Model& model, const IntView& relaxed,
                      const std::vector<int>& parts, const std::vector<double>& rotation);

// The rename protocol (collective): a checkpoint is written to a temporary name (`tmp`); after
// every rank has closed it (a barrier), rank 0 renames it to `file`, so that a crash while
// writing leaves every earlier checkpoint intact. RunError on every rank when it fails.
void commitCheckpoint(const std::string& tmp, const std::string& file);

// The checkpoints <dir>/<prefix>.ckpt.<step>.h5, by step.
std::map<long long, std::string> checkpointSeries(const std::string& dir,
                                                  const std::string& prefix);
std::string checkpointName(const std::string& dir, const std::string& prefix, long long step);

}  // namespace shrike
