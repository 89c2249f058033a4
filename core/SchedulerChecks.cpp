// The scheduler's checks of the state after each step (theory.md §8; README "Faults"): a
// non-finite value in any field of particles, nodes, elements and material points, and a
// particle or node outside the `Limits` bounding box, each reported naming the item, its part,
// its position, the step and the time.
#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "core/Comm.hpp"
#include "core/Error.hpp"
#include "core/Scheduler.hpp"

namespace shrike {

namespace {
// The first of items 0..n-1 with a non-finite component in `view`, or -1 (integer views: -1).
template <class V>
int firstNonFinite(const V& view, int n) {
  using T = typename V::non_const_value_type;
  if constexpr (!std::is_floating_point_v<T>) {
    return -1;
  } else {
    if (n <= 0 || view.extent(0) == 0) return -1;
    int first = INT_MAX;
    const int m = view.extent(0) < size_t(n) ? int(view.extent(0)) : n;
    const int nc = componentsOf(view);
    Kokkos::parallel_reduce(
        "shrike::check_finite", RangePolicy(0, m),
        KOKKOS_LAMBDA(int i, int& b) {
          bool ok = true;
          for (int k = 0; k < nc; ++k) ok = ok && kmath::isfinite(component(view, i, k));
          if (!ok && i < b) b = i;
        },
        Kokkos::Min<int>(first));
    return first == INT_MAX ? -1 : first;
  }
}

// "nan" / "inf" / "-inf" of the first non-finite component of item i, with the component.
template <class V>
std::string badValue(const V& view, int i) {
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), view);
  std::ostringstream s;
  if constexpr (int(V::rank) == 1) {
    s << h(i);
  } else {
    for (size_t k = 0; k < h.extent(1); ++k)
      if (!std::isfinite(h(i, k))) {
        s << h(i, k) << " in component " << k;
        break;
      }
  }
  return s.str();
}

std::string vec(const double* v) {
  std::ostringstream s;
  s << "(" << v[0] << ", " << v[1] << ", " << v[2] << ")";
  return s.str();
}

template <class V>
std::array<double, 3> hostVec(const V& view, int i) {
  auto sub = Kokkos::subview(view, i, Kokkos::ALL());
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), sub);
  return {h(0), h(1), h(2)};
}

template <class V>
auto hostValue(const V& view, int i) {
  auto sub = Kokkos::subview(view, std::make_pair(i, i + 1));
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), sub);
  return h(0);
}

std::string where(const Model& model) {
  std::ostringstream s;
  s << " at step " << model.t.step << ", time " << model.t.time;
  return s.str();
}

std::string partName(const Model& model, int part) {
  return part >= 0 && size_t(part) < model.partNames.size() ? model.partNames[size_t(part)]
                                                            : std::string("?");
}

// The first of items 0..n-1 (active ones, when `status` is given) outside the box lo - hi, or -1.
int firstOutside(const Vec3View& x, int n, const IntView& status, const double (&box0)[3],
                 const double (&box1)[3]) {
  const double lo[3] = {box0[0], box0[1], box0[2]};
  const double hi[3] = {box1[0], box1[1], box1[2]};
  int first = INT_MAX;
  const bool all = status.extent(0) == 0;
  Kokkos::parallel_reduce(
      "shrike::check_bounding_box", RangePolicy(0, n),
      KOKKOS_LAMBDA(int i, int& b) {
        if (!all && status(i) != kActive) return;
        bool in = true;
        for (int d = 0; d < 3; ++d) in = in && x(i, d) >= lo[d] && x(i, d) <= hi[d];
        if (!in && i < b) b = i;
      },
      Kokkos::Min<int>(first));
  return first == INT_MAX ? -1 : first;
}

}  // namespace

// The new positions, before the neighbour search bins them: an overflow to inf (from huge but
// finite velocities) is reported here rather than meeting the cell grid.
void Scheduler::checkPositions(const Model& model) const {
  std::string msg;
  const auto& P = model.particles;
  int i = firstNonFinite(P.x, P.numOwned);
  if (i >= 0) {
    const auto x = hostVec(P.x, i), v = hostVec(P.v, i);
    std::ostringstream s;
    s << "non-finite position of particle " << hostValue(P.gid, i) << " of part '"
      << partName(model, hostValue(P.part, i)) << "': x = " << vec(x.data())
      << ", v = " << vec(v.data()) << where(model);
    msg = s.str();
  } else if (model.nodes.count > 0) {
    const auto& N = model.nodes;
    i = firstNonFinite(N.x, N.count);
    if (i >= 0) {
      const auto x = hostVec(N.x, i), v = hostVec(N.v, i);
      std::ostringstream s;
      s << "non-finite position of node " << hostValue(N.gid, i) << " of part '"
        << partName(model, hostValue(N.part, i)) << "': x = " << vec(x.data())
        << ", v = " << vec(v.data()) << where(model);
      msg = s.str();
    }
  }
  stopRunIfAny(msg);
}

void Scheduler::setBoundingBox(std::array<double, 3> lower, std::array<double, 3> upper) {
  boxOn_ = true, boxLo_ = lower, boxHi_ = upper;
}

// theory.md §8: the state after the forces. A non-finite value in any field of a particle, a
// node or an element's material points, or a particle or node outside the bounding box
// (Shrike/Limits) stops the run on every rank, naming the item (issue 8).
void Scheduler::checkState(const Model& model) const {
  std::string msg;
  {
    ParticleSet P = model.particles;  // shallow: views are reference counted
    int k = 0;
    P.forEachField([&](const auto& view) {
      const char* name = ParticleSet::kFieldNames[k++];
      if (!msg.empty()) return;
      const int i = firstNonFinite(view, P.numOwned);
      if (i < 0) return;
      const auto x = hostVec(P.x, i);
      std::ostringstream s;
      s << "non-finite value (" << badValue(view, i) << ") in field '" << name << "' of particle "
        << hostValue(P.gid, i) << " of part '" << partName(model, hostValue(P.part, i))
        << "' at x = " << vec(x.data()) << where(model);
      msg = s.str();
    });
  }
  if (msg.empty() && model.nodes.count > 0) {
    NodeData N = model.nodes;
    int k = 0;
    N.forEachField([&](const auto& view) {
      const char* name = NodeData::kFieldNames[k++];
      if (!msg.empty()) return;
      const int i = firstNonFinite(view, N.count);
      if (i < 0) return;
      const auto x = hostVec(N.x, i);
      std::ostringstream s;
      s << "non-finite value (" << badValue(view, i) << ") in field '" << name << "' of node "
        << hostValue(N.gid, i) << " of part '" << partName(model, hostValue(N.part, i))
        << "' at x = " << vec(x.data()) << where(model);
      msg = s.str();
    });
  }
  for (const auto& block : model.elements) {
    if (!msg.empty()) break;
    // A rigid body's elements carry no state that changes (its nodes are checked above).
    if (block.numElements() == 0 || block.body >= 0) continue;
    ElementBlockData E = block;
    const int per = E.pointsPerElement();
    auto report = [&](const auto& view, int element, const std::string& what) {
      const std::string label = view.label();
      const std::string name = label.substr(label.rfind('.') + 1);
      double c[3] = {0, 0, 0};
      auto conn = Kokkos::create_mirror_view_and_copy(HostSpace(), E.connectivity);
      auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x);
      const int npe = int(conn.extent(1));
      for (int a = 0; a < npe; ++a)
        for (int d = 0; d < 3; ++d) c[d] += x(conn(element, a), d) / npe;
      std::ostringstream s;
      s << "non-finite value (" << what << ") in field '" << name << "' of element "
        << hostValue(E.gid, element) << " of part '" << partName(model, E.part) << "' (block '"
        << E.name << "') at centroid " << vec(c) << where(model);
      msg = s.str();
    };
    E.forEachElementField([&](const auto& view) {
      if (!msg.empty()) return;
      const int i = firstNonFinite(view, E.numElements());
      if (i >= 0) report(view, i, badValue(view, i));
    });
    E.forEachPointField([&](const auto& view) {
      if (!msg.empty()) return;
      const int i = firstNonFinite(view, E.numElements() * per);
      if (i >= 0)
        report(view, i / per,
               badValue(view, i) + (per > 1 ? ", point " + std::to_string(i % per + 1) : ""));
    });
  }
  if (msg.empty() && boxOn_) {
    const double lo[3] = {boxLo_[0], boxLo_[1], boxLo_[2]};
    const double hi[3] = {boxHi_[0], boxHi_[1], boxHi_[2]};
    auto outside = [&](const Vec3View& x, int n, const IntView& status) {
      return firstOutside(x, n, status, lo, hi);
    };
    auto box = [&] {
      return "the bounding box " + vec(lo) + " - " + vec(hi) +
             " (Shrike/Limits/Bounding Box Lower Corner, Upper Corner)";
    };
    const auto& P = model.particles;
    int i = outside(P.x, P.numOwned, P.status);
    if (i >= 0) {
      const auto x = hostVec(P.x, i), v = hostVec(P.v, i);
      std::ostringstream s;
      s << "particle " << hostValue(P.gid, i) << " of part '"
        << partName(model, hostValue(P.part, i)) << "' left " << box() << ": x = " << vec(x.data())
        << ", v = " << vec(v.data()) << where(model);
      msg = s.str();
    } else if (model.nodes.count > 0) {
      const auto& N = model.nodes;
      i = outside(N.x, N.count, IntView());
      if (i >= 0) {
        const auto x = hostVec(N.x, i), v = hostVec(N.v, i);
        std::ostringstream s;
        s << "node " << hostValue(N.gid, i) << " of part '" << partName(model, hostValue(N.part, i))
          << "' left " << box() << ": x = " << vec(x.data()) << ", v = " << vec(v.data())
          << where(model);
        msg = s.str();
      }
    }
  }
  stopRunIfAny(msg);
}

}  // namespace shrike
