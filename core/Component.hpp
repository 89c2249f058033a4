// What the scheduler runs. A component joins named phases of the step (theory.md §8) and may
// bound the time step and add to the global sums. Components never call MPI nor start a
// collective: the scheduler refreshes halos and reduces the global sums between phases, and
// what a component needs combined over the ranks midway through its work it declares between
// two stages of that work (runStage, core/Collective.hpp), which the scheduler combines.
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/Collective.hpp"
#include "core/Model.hpp"

namespace shrike {

// The phases of one step, in the order the scheduler runs them.
enum class Phase {
  Neighbours,   // neighbour lists (LPOCA grid), contact search
  Rates,        // density rate, velocity gradient (theory.md eqs. 12, 15, 16)
  Materials,    // stress and state update (Jaumann rate, EOS, return mapping)
  Forces,       // internal forces and energy rate (eqs. 13, 14), FE internal forces
  Contact,      // penalty contact forces
  Constraints,  // boundary conditions on the new velocities
  Update,       // fields advanced with their rates after the positions (e, h)
};
const char* phaseName(Phase p);
constexpr int kNumPhases = 7;

class StateWriter;
class StateReader;

class Component {
 public:
  virtual ~Component() = default;
  virtual std::string name() const = 0;
  virtual std::vector<Phase> phases() const = 0;
  // The component's work in a phase, when it needs nothing combined over the ranks midway.
  virtual void run(Phase, Model&) {}
  // The work in stages, when it does (a rigid body's resultant force, a contact's fastest
  // particle, its total force): stage k = 0, 1, ... reads in `c` the combination over the ranks
  // of what stage k - 1 declared there (core/Collective.hpp), may declare what the next stage
  // needs, and returns false when the work is done. Every rank goes through the same stages,
  // so a stage declares the same kinds of values on every rank. The default: run() alone.
  virtual bool runStage(Phase phase, int stage, Model& model, Collective& c) {
    (void)stage, (void)c;
    run(phase, model);
    return false;
  }
  // The field groups this component reads on ghost particles in a phase: the scheduler
  // refreshes them just before that phase (theory.md §6).
  virtual std::vector<std::pair<Phase, FieldGroup>> ghostFields() const { return {}; }
  // The largest stable step this component allows at the current state.
  virtual double stableTimeStep(const Model&) const {
    return std::numeric_limits<double>::infinity();
  }
  // The item (particle or element: id, part, position) that limits this component's step, for
  // the message when the step collapses below the floor; "" when it cannot say.
  virtual std::string timeStepItem(const Model&) const { return ""; }
  // True when this component's neighbour data no longer cover the particles' motion (the
  // Verlet skin is used up): the scheduler then migrates, re-sorts and rebuilds on all ranks.
  virtual bool needsRebuild(const Model&) const { return false; }
  // Between two steps, before the neighbour search (theory.md §4.6): turns items into others
  // (failed solid elements into particles), in stages as runStage. Sets `converted` (the same
  // on every rank) when particles were woken or moved, and the scheduler then migrates,
  // re-sorts and rebuilds. Not called in the pre-load.
  virtual bool convertItems(int stage, Model& model, Collective& c, bool& converted) {
    (void)stage, (void)model, (void)c, (void)converted;
    return false;
  }
  // The distance within which this component's items interact (halo width, sort cell size).
  virtual double interactionRange(const Model&) const { return 0; }
  // Adds this rank's share of energies and other history quantities: each item's term (or a
  // rank's accumulator that is itself an ExactSum of item terms), so that the totals do not
  // depend on the decomposition.
  virtual void addSums(const Model&, LocalSums&) const {}
  // Checkpoint and restart (core/io/Checkpoint.hpp): the state this component carries from
  // step to step beyond the model's fields (accumulated energies and works, search schedules),
  // written into and read from the component's own scope. Default: no state.
  virtual void saveState(StateWriter&, const Model&) const {}
  virtual void loadState(const StateReader&, Model&) {}
  // The pre-load stage (theory.md §4.5, core/Preload.hpp): true for the components that take
  // part in it (the FE solvers, the velocity constraints); the others are not run while
  // Model::preload is set.
  virtual bool preload() const { return false; }
  // At the start of the impact stage after a pre-load: the works this component accumulated
  // during the pre-load (which are not part of the run's energy balance) start again from zero.
  virtual void afterPreload(Model&) {}
};

// A part: builds items (particles, elements) of a mesh block into the model, and adds the
// solvers it needs to the scheduler. Registered under the part's Type ("SPH", ...).
class Part {
 public:
  static constexpr const char* kKind = "Part";
  virtual ~Part() = default;
  virtual void build(Model& model) = 0;
  // True for a part built from another part's items (particles converted from a Solid part):
  // it is built after all the others.
  virtual bool buildsOnOtherParts() const { return false; }
};

// A boundary condition, initial condition or other component selected by Type in the input.
class BoundaryCondition : public Component {
 public:
  static constexpr const char* kKind = "Boundary Condition";
  // Called once the parts are built (sets resolved, initial values applied).
  virtual void setup(Model&) {}
  // The set-up in stages, when it needs values combined over the ranks (as runStage). The
  // default: setup() alone.
  virtual bool setupStage(int stage, Model& model, Collective& c) {
    (void)stage, (void)c;
    setup(model);
    return false;
  }
};

// A monitor: time-history columns measured on the model's state (Component::addSums), selected
// by Type in the 'Monitors' list. It joins no phase and changes nothing.
class Monitor : public BoundaryCondition {
 public:
  static constexpr const char* kKind = "Monitor";
  // Called once the parts are built, before the decomposition (every rank holds every item);
  // setup() follows after it.
  virtual void prepare(Model&) {}
  std::vector<Phase> phases() const override { return {}; }
  void run(Phase, Model&) override {}
};

// A contact interface between parts (theory.md §5), selected by Type in the 'Contacts' list.
class ContactInterface : public BoundaryCondition {
 public:
  static constexpr const char* kKind = "Contact";
  // Called once the parts are built, before the decomposition (e.g. to ask that a block's
  // interior face nodes be held by every rank: ElementBlockData::allFaceNodesEverywhere).
  virtual void prepare(Model&) {}
};

}  // namespace shrike
