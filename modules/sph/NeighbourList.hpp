// Neighbour lists by the paper's LPOCA search (theory.md §2.6): particles binned in cells of
// half the smallest interaction range, each particle testing the rows of cells within its own
// range, no cap on neighbours per particle. The list
// holds every pair within the range plus a Verlet skin and is reused until a particle has
// moved half the skin or its h has grown past the margin.
#pragma once

#include "core/Particles.hpp"
#include "core/Views.hpp"

namespace shrike {

struct NeighbourList {
  IntView offsets;  // numCentres + 1
  IntView list;     // neighbour indices (owned or ghost), centres excluded
  int numCentres = 0;
  // Ordered half list (buildOrderedHalfList): the centres in ascending key order.
  IntView order;
  IntView scratch;  // the build's workspace, handed to the next build for reuse
  long long numPairs() const { return numCentres ? (long long)list.extent(0) : 0; }
};

// Pairs (i, k), i in [0, numCentres), k in [0, numItems), k != i, with
// |x_i - x_k| < 2 max(h_i, h_k) (1 + hMargin) + skin.
// With `half`, a pair of two centres is listed once (at the smaller index); pairs of a centre
// and a non-centre (a ghost) are always listed, at the centre.
// `previous`: the list this one replaces, whose workspace is reused. With `status`, only items
// of status kActive are listed (centres and neighbours): the others interact with nothing until
// a rebuild (a dormant particle is woken only at a conversion, which is followed by one).
NeighbourList buildNeighbourList(const Vec3View& x, const ScalarView& h, int numCentres,
                                 int numItems, double hMargin, double skin, bool half = false,
                                 const NeighbourList* previous = nullptr,
                                 const IntView* status = nullptr);

// The ordered half list of rank-independent pair sums (theory.md §6.4): every item (owned or
// ghost) is a centre; a pair is listed once, at the item of the smaller `key` (a global order:
// particle id and mirror image), each row sorted by ascending key, and pairs of two ghosts are
// left out; `order` lists the centres by ascending key. A pair loop that visits the centres in
// that order and adds each pair to both items (to owned items only) then sums every owned
// particle's terms in one order fixed by the keys: the lower-key partners' terms in ascending
// key order, then its own row's — whatever the decomposition.
NeighbourList buildOrderedHalfList(const Vec3View& x, const ScalarView& h, const GidView& key,
                                   int numOwned, int numItems, double hMargin, double skin,
                                   const NeighbourList* previous = nullptr,
                                   const IntView* status = nullptr);

// The same pairs by testing every pair: the reference for tests.
NeighbourList bruteForceNeighbourList(const Vec3View& x, const ScalarView& h, int numCentres,
                                      int numItems, double hMargin, double skin, bool half = false);

}  // namespace shrike
