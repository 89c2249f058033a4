// Part type "SPH": particles from an Exodus SPHERE block, or generated on a lattice.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/Component.hpp"
#include "core/Error.hpp"
#include "core/InitialState.hpp"
#include "core/InitialVelocity.hpp"
#include "core/Registry.hpp"
#include "core/Scheduler.hpp"
#include "core/meshgen/Generators.hpp"
#include "modules/materials/Material.hpp"
#include "modules/sph/SolidToSph.hpp"
#include "modules/sph/SphSolver.hpp"

namespace shrike {

namespace {

class SphPart : public Part {
 public:
  static Spec spec() {
    Spec s;
    s.stringRequired("Material", "name of the material (a sublist of 'Materials')");
    s.string("Block", "",
             "Exodus SPHERE block holding the particles (or, with Generate = 'Fill Block' or "
             "'Hex Block', the HEX8 block to fill or turn into particles)");
    s.string("Generate", "None",
             "generate the particles instead: on a simple-cubic lattice ('Box', 'Sphere', "
             "'Cylinder', 'Bird', 'Fill Block': the lattice points inside a HEX8 block), or from "
             "the elements of a HEX8 block ('Hex Block': n^3 particles per element, each with "
             "its sub-cell's volume, at its centroid), or from a Solid part's elements as they "
             "fail during the run ('Converted', see 'Source Part')")
        .oneOf(
            {"None", "Box", "Sphere", "Cylinder", "Bird", "Fill Block", "Hex Block", "Converted"});
    s.string("Source Part", "",
             "Generate = 'Converted': the Solid part whose hex8 elements turn into this part's "
             "particles when they fail (its material's erosion strain or Johnson-Cook damage, "
             "FE/'Erosion Time Step', inversion; theory.md §4.6, LS-DYNA "
             "*DEFINE_ADAPTIVE_SOLID_TO_SPH). n^3 dormant particles per element ('Particles Per "
             "Edge') wait without mass until their element fails, then take its mass, momentum, "
             "stress, plastic strain, damage and internal energy; 'Material' must be the Solid "
             "part's");
    s.boolean("Scale To Nominal Mass", false,
              "generated particles: scale every particle's mass so that the part's mass is the "
              "density times the shape's nominal volume (the lattice's volume differs from it by "
              "the cells cut by the surface; set-up reports both). Not with a clip");
    s.integer("Particles Per Edge", 1,
              "Hex Block, Converted: n, the particles along each edge of an element (n^3 per "
              "element; h0 = CSLH x the cube root of each particle's volume, so it follows the "
              "local element size)")
        .min(1)
        .max(10);
    s.real("Spacing", 0, "mm",
           "lattice spacing of generated particles; for SPHERE blocks, overrides the spacing "
           "taken from the volume attribute (0: from the attribute)")
        .nonNegative();
    s.vec3("Lower Corner", {0, 0, 0}, "mm", "Box: lower corner");
    s.vec3("Upper Corner", {0, 0, 0}, "mm", "Box: upper corner");
    s.vec3("Center", {0, 0, 0}, "mm", "Sphere, Bird: centre; Cylinder: centre of the base");
    s.vec3("Axis", {1, 0, 0}, "", "Cylinder, Bird: axis direction");
    s.real("Radius", 0, "mm", "Sphere, Cylinder: radius").nonNegative();
    s.real("Diameter", 0, "mm", "Bird: diameter").nonNegative();
    s.real("Length", 0, "mm", "Cylinder: length; Bird: total length (hemispheres included)")
        .nonNegative();
    s.vec3("Clip Lower Corner", {-1e30, -1e30, -1e30}, "mm",
           "generated particles: keep only those inside the box from this corner to 'Clip "
           "Upper Corner' (a half or quarter of a symmetric body, with 'Symmetry Plane' "
           "conditions on the cuts); default: no clip");
    s.vec3("Clip Upper Corner", {1e30, 1e30, 1e30}, "mm",
           "generated particles: see 'Clip Lower Corner'");
    s.real("CSLH", 1.2, "",
           "initial smoothing length h0 = CSLH x particle spacing (LS-DYNA *SECTION_SPH CSLH; "
           "1.05-1.3 usual, 1.6 for the Sod tube). Between 0.5 and 3: below 0.5 the kernel "
           "support 2h holds no neighbour of a lattice particle; at 3 a particle already has "
           "about 900 neighbours (the cost grows as CSLH^3)")
        .min(0.5)
        .max(3);
    s.real("HMIN", 0.2, "", "smallest h as a fraction of h0").positive();
    s.real("HMAX", 2.0, "", "largest h as a fraction of h0").positive();
    s.real("Max Velocity", 0, "mm/ms",
           "a particle whose speed exceeds this is deactivated: it stops interacting (skipped "
           "as a centre and as a neighbour, no stress), moves on at its last velocity and stays "
           "in the output with STATUS = 2 (LS-DYNA *CONTROL_SPH MAXV, here per part; theory.md "
           "§3.3); 0: never")
        .nonNegative();
    s.vec3("Initial Velocity", {0, 0, 0}, "mm/ms", "initial velocity of every particle");
    addInitialVelocityFieldSpec(s);
    s.real("Initial Specific Energy", -1, "J/kg",
           "initial specific internal energy e (J/kg = mm^2/ms^2); -1: the EOS's E0")
        .min(-1);
    addInitialStateFieldsSpec(s, true);
    return s;
  }

  bool buildsOnOtherParts() const override { return p_.string("Generate") == "Converted"; }

  explicit SphPart(const Params& p) : p_(p) {
    if (p.real("HMIN") > 1 || p.real("HMAX") < 1)
      p.fail("need HMIN <= 1 <= HMAX (got HMIN = " + std::to_string(p.real("HMIN")) +
             ", HMAX = " + std::to_string(p.real("HMAX")) + ")");
  }

  void build(Model& model) override {
    const Params& p = p_;
    const std::string gen = p.string("Generate");
    const double dx = p.real("Spacing");
    MeshData lattice;
    const MeshBlock* block = nullptr;
    const MeshData* source = &model.mesh;
    auto needSpacing = [&] {
      if (dx <= 0) p.fail("Generate = '" + gen + "' needs a positive 'Spacing'");
    };
    if (gen != "Converted" && p.given("Source Part"))
      p.fail("'Source Part' applies to Generate = 'Converted' only (this part has Generate = '" +
             gen + "')");
    if (gen == "Converted") {
      buildConverted(model);
      return;
    }
    if (gen == "None") {
      const std::string name = p.string("Block");
      if (name.empty())
        p.fail("give either 'Block' (an Exodus SPHERE block) or 'Generate' (a lattice shape)");
      block = &model.mesh.blocks[size_t(model.meshBlock(name, ElementType::Sphere, p))];
      model.claimBlock(name, p);
    } else if (gen == "Hex Block") {
      // The particles' volumes are the elements' sub-cells: a spacing would override them.
      if (p.given("Spacing"))
        p.fail(
            "Generate = 'Hex Block' takes each particle's volume from its element: "
            "'Spacing' does not apply (use 'Particles Per Edge')");
      if (p.string("Block").empty()) p.fail("Generate = 'Hex Block' needs 'Block' (a HEX8 block)");
      model.claimBlock(p.string("Block"), p);
    } else {
      if (gen != "Fill Block" && !p.string("Block").empty())
        p.fail("give either 'Block' = '" + p.string("Block") + "' or Generate = '" + gen +
               "', not both");
      needSpacing();
    }
    if (gen == "None" && p.given("Scale To Nominal Mass"))
      p.fail("'Scale To Nominal Mass' applies to generated particles (this part reads block '" +
             p.string("Block") + "', whose particles carry their own volumes)");
    if (gen != "Hex Block" && p.given("Particles Per Edge"))
      p.fail("'Particles Per Edge' applies to Generate = 'Hex Block' or 'Converted' only");
    // The generators' messages name the shape; the part's path says where it came from.
    try {
      generate(model, gen, dx, lattice);
    } catch (const InputError& e) {
      const std::string what = e.what();
      if (what.rfind("mesh generator ", 0) == 0) p.fail(what);
      throw;
    }
    const bool clip = p.given("Clip Lower Corner") || p.given("Clip Upper Corner");
    if ((gen == "None" || gen == "Hex Block") && clip)
      p.fail(
          "'Clip Lower Corner' and 'Clip Upper Corner' apply to particles generated on a "
          "lattice only (this part " +
          std::string(gen == "None" ? "reads" : "turns into particles") + " block '" +
          p.string("Block") + "')");
    if (gen != "None" && clip && !lattice.blocks.empty()) {
      const auto lo = p.vec3("Clip Lower Corner"), hi = p.vec3("Clip Upper Corner");
      for (int d = 0; d < 3; ++d)
        if (!(hi[d] > lo[d]))
          p.fail("'Clip Upper Corner' must exceed 'Clip Lower Corner' in x, y and z");
      lattice = clipParticles(lattice, lo, hi, dx);
    }
    if (gen != "None") {
      if (lattice.blocks.empty() || lattice.blocks[0].numElements() == 0)
        p.fail("Generate = '" + gen + "' produced no particles" +
               (clip ? std::string(" inside the box 'Clip Lower Corner' ... 'Clip Upper Corner'")
                     : std::string(" (shape smaller than 'Spacing'?)")));
      block = &lattice.blocks[0];
      source = &lattice;
    }
    const double scale = gen == "None" ? 1.0 : nominalScale(model, gen, *block, clip);
    addParticles(model, *source, *block, gen == "None" ? p.string("Block") : p.name(), scale);
  }

 private:
  void generate(Model& model, const std::string& gen, double dx, MeshData& lattice) const {
    const Params& p = p_;
    {
      if (gen == "Box") {
        const auto lo = p.vec3("Lower Corner"), hi = p.vec3("Upper Corner");
        for (int d = 0; d < 3; ++d)
          if (!(hi[d] > lo[d])) p.fail("'Upper Corner' must exceed 'Lower Corner' in x, y and z");
        lattice = particleBox(p.name(), lo, hi, dx);
      } else if (gen == "Sphere") {
        positive("Radius");
        lattice = particleSphere(p.name(), p.vec3("Center"), p.real("Radius"), dx);
      } else if (gen == "Cylinder") {
        positive("Radius"), positive("Length");
        lattice = particleCylinder(p.name(), p.vec3("Center"), axis(), p.real("Radius"),
                                   p.real("Length"), dx);
      } else if (gen == "Bird") {
        positive("Diameter"), positive("Length");
        if (p.real("Length") < p.real("Diameter"))
          p.fail("a bird's 'Length' must be at least its 'Diameter'");
        lattice = particleBird(p.name(), p.vec3("Center"), axis(), p.real("Diameter"),
                               p.real("Length"), dx);
      } else if (gen == "Fill Block") {
        const std::string name = p.string("Block");
        model.meshBlock(name, ElementType::Hex8, p);
        lattice = particleFillHex(model.mesh, name, dx, p.name());
      } else if (gen == "Hex Block") {
        const std::string name = p.string("Block");
        model.meshBlock(name, ElementType::Hex8, p);
        lattice = particlesFromHex(model.mesh, name, p.integer("Particles Per Edge"), p.name());
      }
    }
  }

  // The nominal volume of the generated shape against the particles' (their volume
  // attributes), reported at set-up; the factor that scales the particles' masses to it with
  // 'Scale To Nominal Mass', else 1. A clipped part has no nominal volume here.
  double nominalScale(Model& model, const std::string& gen, const MeshBlock& b, bool clip) const {
    const Params& p = p_;
    const bool scale = p.boolean("Scale To Nominal Mass");
    if (clip && scale)
      p.fail(
          "'Scale To Nominal Mass' needs the whole shape: the part is clipped ('Clip Lower "
          "Corner' ... 'Clip Upper Corner'), whose nominal volume Shrike does not know");
    if (clip) return 1.0;
    double nominal = 0;
    if (gen == "Box") {
      const auto lo = p.vec3("Lower Corner"), hi = p.vec3("Upper Corner");
      nominal = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
    } else if (gen == "Sphere") {
      nominal = 4.0 / 3.0 * M_PI * std::pow(p.real("Radius"), 3);
    } else if (gen == "Cylinder") {
      nominal = M_PI * p.real("Radius") * p.real("Radius") * p.real("Length");
    } else if (gen == "Bird") {
      nominal = birdVolume(p.real("Diameter"), p.real("Length"));
    } else {  // Fill Block, Hex Block: the HEX8 block's volume
      nominal = meshVolume(model.mesh, model.meshBlock(p.string("Block"), ElementType::Hex8, p));
    }
    double volume = 0;
    const size_t na = b.attributeNames.size();
    for (int e = 0; e < b.numElements(); ++e) volume += b.attributes[size_t(e) * na + 1];
    const double rho = materials(model)[materials(model).id(p.string("Material"), p)].density();
    if (model.rootRank())
      std::printf(
          "part '%s': %d particles, volume %.6g mm^3 = %.2f %% of the shape's %.6g "
          "(Generate = '%s'); mass %.6g kg%s\n",
          p.name().c_str(), b.numElements(), volume, 100 * volume / nominal, nominal, gen.c_str(),
          rho * volume,
          scale ? (", scaled to the nominal " + std::to_string(rho * nominal) + " kg").c_str()
                : "");
    return scale ? nominal / volume : 1.0;
  }

  void positive(const char* name) const {
    if (!(p_.real(name) > 0)) p_.fail(std::string("'") + name + "' must be positive here");
  }
  std::array<double, 3> axis() const {
    auto a = p_.vec3("Axis");
    const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!(n > 0)) p_.fail("'Axis' must be a non-zero vector");
    return {a[0] / n, a[1] / n, a[2] / n};
  }

  // Generate = 'Converted' (theory.md §4.6): n^3 dormant particles per element of the source
  // part's hex8 block, at its sub-cells' centroids, and the component that wakes them.
  void buildConverted(Model& model) {
    const Params& p = p_;
    const std::string src = p.string("Source Part");
    const Params parts = model.input.sublist("Parts");
    std::vector<std::string> solids;
    for (const auto& n : parts.sublistNames())
      if (parts.sublist(n).string("Type") == "Solid") solids.push_back(n);
    const std::string choices = solids.empty() ? std::string("this input has no Solid part")
                                               : "the Solid parts: " + joinQuoted(solids);
    if (src.empty())
      p.fail(
          "Generate = 'Converted' needs 'Source Part', the Solid part whose failing elements "
          "become this part's particles (" +
          choices + ")");
    if (!parts.hasSublist(src))
      p.fail("'Source Part' = '" + src + "' is not a part of this input (" + choices + ")");
    const Params sp = parts.sublist(src);
    if (sp.string("Type") != "Solid")
      p.fail("'Source Part' = '" + src + "' is a '" + sp.string("Type") +
             "' part: only the hex8 elements of a Solid part turn into particles (" + choices +
             ")");
    for (const char* k : {"Block", "Spacing", "Initial Velocity", "Initial Specific Energy",
                          "Scale To Nominal Mass", "Clip Lower Corner", "Clip Upper Corner"})
      if (p.given(k))
        p.fail(std::string("'") + k +
               "' does not apply to Generate = 'Converted': the particles take their place, "
               "size, velocity and state from their element when it fails");
    const InitialStateFields state(p, model, -1, false);
    if (InitialVelocityField(p, model, false).active() || state.hasDensity() || state.hasEnergy() ||
        state.hasPlasticStrain())
      p.fail(
          "'Initial Velocity Field' and 'Initial State Fields' do not apply to Generate = "
          "'Converted': the particles take their velocity and state from their element");
    MaterialLibrary& lib = materials(model);
    if (sp.string("Material") != p.string("Material"))
      p.fail("particles converted from part '" + src + "' take its material '" +
             sp.string("Material") + "': set 'Material' = '" + sp.string("Material") +
             "' (it is '" + p.string("Material") + "')");
    const int sourcePart = model.partId(src);
    const int block = SolidToSph::sourceBlock(model, sourcePart);
    if (block < 0 || model.elements[size_t(block)].body >= 0)
      p.fail("'Source Part' = '" + src + "' has no deformable hex8 elements (" +
             (block < 0 ? std::string("none were built") : std::string("its material is Rigid")) +
             ")");
    const Material& mat = lib[lib.id(p.string("Material"), p)];
    const double erosionStep = model.input.sublist("FE").real("Erosion Time Step");
    const ElementBlockData& source = model.elements[size_t(block)];
    if (!(mat.erosionStrain() > 0) && !mat.hasDamage() && !(erosionStep > 0) &&
        !(source.erosionStepRatio > 0) && !(source.erosionJacobian > 0))
      p.fail("part '" + src +
             "' has no failure criterion, so none of its elements would ever turn into "
             "particles: give its material '" +
             mat.name() +
             "' an 'Erosion Plastic Strain' or Johnson-Cook damage constants (D1-D5), give the "
             "part an 'Erosion Time Step Ratio' or an 'Erosion Jacobian', or set "
             "FE/'Erosion Time Step'");
    for (const auto& c : model.scheduler->components())
      if (auto* other = dynamic_cast<const SolidToSph*>(c.get()))
        if (other->sourcePart() == sourcePart)
          p.fail("part '" + src +
                 "' is already the 'Source Part' of another SPH part: its "
                 "elements can turn into one part's particles only");
    // The dormant particles, from the elements' reference geometry (every rank holds every
    // element before the decomposition).
    const ElementBlockData& E = source;
    const int n = p.integer("Particles Per Edge");
    auto conn = Kokkos::create_mirror_view_and_copy(HostSpace(), E.connectivity);
    auto x0 = Kokkos::create_mirror_view_and_copy(HostSpace(), model.nodes.x0);
    auto egid = Kokkos::create_mirror_view_and_copy(HostSpace(), E.gid);
    std::vector<Point3> points;
    std::vector<double> radii, volumes;
    std::vector<HexSubCell> cells;
    for (int el = 0; el < E.numElements(); ++el) {
      std::array<Point3, 8> c;
      for (int a = 0; a < 8; ++a)
        for (int d = 0; d < 3; ++d) c[size_t(a)][size_t(d)] = x0(conn(el, a), d);
      if (!hexSubCells(c, n, cells))
        p.fail("element " + std::to_string(egid(el)) + " of part '" + src +
               "' is inverted or degenerate (det J <= 0 inside it)");
      for (const auto& cell : cells) {
        points.push_back(cell.centroid);
        radii.push_back(0.5 * std::cbrt(cell.volume));
        volumes.push_back(cell.volume);
      }
    }
    const MeshData lattice = particleMesh(p.name(), points, radii, volumes);
    const int first = model.particles.numOwned;
    const long long firstGid = addParticles(model, lattice, lattice.blocks[0], p.name(), 1.0);
    // Dormant: no mass, at rest, not interacting, until the element fails.
    auto& P = model.particles;
    const auto range = std::make_pair(first, P.numOwned);
    Kokkos::deep_copy(Kokkos::subview(P.status, range), int(kDormant));
    Kokkos::deep_copy(Kokkos::subview(P.m, range), 0.0);
    Kokkos::deep_copy(Kokkos::subview(P.v, range, Kokkos::ALL), 0.0);
    // A converted particle does not fail again: its material is the element's without the
    // failure criteria that converted it.
    SolidToSphOptions o;
    o.material = lib.withoutFailure(lib.id(p.string("Material"), p));
    Kokkos::deep_copy(Kokkos::subview(P.material, range), o.material);
    // The element's temperature at the conversion replaces this (SolidToSph::wake).
    Kokkos::deep_copy(Kokkos::subview(P.temperature, range), lib[o.material].initialTemperature());
    o.sourcePart = sourcePart;
    o.targetPart = model.partId(p.name());
    o.perEdge = n;
    o.cslh = p.real("CSLH");
    const int n3 = n * n * n;
    for (int el = 0; el < E.numElements(); ++el)
      o.firstParticle[egid(el)] = firstGid + GlobalId(el) * n3;
    model.scheduler->add(std::make_shared<SolidToSph>(std::move(o)));
    if (model.rootRank())
      std::printf(
          "part '%s': %d dormant particles for the %d elements of part '%s' (%d per element)\n",
          p.name().c_str(), lattice.blocks[0].numElements(), E.numElements(), src.c_str(), n3);
  }

  // Adds the particles of block b; returns the global id of the first.
  long long addParticles(Model& model, const MeshData& mesh, const MeshBlock& b,
                         const std::string& what, double massScale) {
    const Params& p = p_;
    MaterialLibrary& lib = materials(model);
    const int mat = lib.id(p.string("Material"), p);
    const Material& material = lib[mat];
    if (material.rigid())
      p.fail("material '" + p.string("Material") +
             "' is Rigid: rigid bodies are FE parts "
             "(Type 'Solid' or 'Shell'); SPH particles need a deformable material");
    const int part = model.partId(p.name());
    sphSolver(model).setPartLimits(part, p.real("HMIN"), p.real("HMAX"), p.real("Max Velocity"));
    const int n = b.numElements();

    // Volume of each particle: from the "volume" attribute, or the spacing cubed. A file
    // whose attributes have no names (other writers than ours) gives them in the usual order,
    // radius then volume (the SEACAS SPHERE convention); the reader names them attribute_<k>.
    int volAttr = -1;
    bool unnamed = !b.attributeNames.empty();
    for (size_t k = 0; k < b.attributeNames.size(); ++k) {
      std::string a = b.attributeNames[k];
      for (auto& ch : a) ch = char(std::tolower((unsigned char)ch));
      if (a == "volume") volAttr = int(k);
      unnamed = unnamed && a == "attribute_" + std::to_string(k + 1);
    }
    const double spacing = p.real("Spacing");
    const size_t na = b.attributeNames.size();
    if (volAttr < 0 && unnamed && na >= 2 && spacing <= 0) {
      volAttr = 1;
      if (model.rootRank())
        std::printf(
            "part '%s': the %zu attributes of SPHERE block '%s' have no names; "
            "attribute 1 is taken as the radius and attribute 2 as the volume%s\n",
            p.name().c_str(), na, what.c_str(), na > 2 ? " (the others are not used)" : "");
    }
    if (volAttr < 0 && spacing <= 0) {
      std::string why = "has no 'volume' attribute";
      if (na == 0)
        why = "has no attributes (no particle volumes)";
      else if (unnamed && na == 1)
        why = "has one unnamed attribute, which by position is the radius, not the volume";
      else
        why += " (its attributes: " + joinQuoted(b.attributeNames) + ")";
      p.fail("SPHERE block '" + what + "' " + why +
             ": give 'Spacing' (mm; the volume is its cube)");
    }
    // Particle sets: the part itself, and every node set holding its particles.
    std::vector<std::pair<int, std::vector<char>>> sets;
    auto setBit = [&](const std::string& name) {
      int bit = model.particleSetBit(name);
      if (bit < 0) {
        if (model.particleSets.size() >= 32)
          p.fail("more than 32 particle sets; particle-set membership is a 32-bit mask");
        model.particleSets.push_back(name);
        bit = int(model.particleSets.size()) - 1;
      }
      return bit;
    };
    const int partBit = setBit(p.name());
    std::vector<char> inBlock(size_t(mesh.numNodes()), 0);
    for (int e = 0; e < n; ++e) inBlock[size_t(b.connectivity[size_t(e)])] = 1;
    for (const auto& ns : mesh.nodeSets) {
      std::vector<char> member(size_t(mesh.numNodes()), 0);
      bool any = false;
      for (int nd : ns.nodes)
        if (inBlock[size_t(nd)]) member[size_t(nd)] = 1, any = true;
      if (any) sets.emplace_back(setBit(ns.name), std::move(member));
    }

    auto& P = model.particles;
    long long firstGid = 1;
    {
      auto g = Kokkos::create_mirror_view_and_copy(HostSpace(), P.gid);
      for (int i = 0; i < P.numOwned; ++i) firstGid = std::max(firstGid, (long long)g(i) + 1);
    }
    if (&mesh == &model.mesh)
      model.particleSources.push_back({part, int(&b - mesh.blocks.data()), firstGid});
    const int first = P.appendOwned(n);
    auto hx = Kokkos::create_mirror_view(P.x);
    auto hv = Kokkos::create_mirror_view(P.v);
    auto hm = Kokkos::create_mirror_view(P.m);
    auto hrho = Kokkos::create_mirror_view(P.rho);
    auto he = Kokkos::create_mirror_view(P.e);
    auto hh = Kokkos::create_mirror_view(P.h);
    auto hgid = Kokkos::create_mirror_view(P.gid);
    auto hmat = Kokkos::create_mirror_view(P.material);
    auto hpart = Kokkos::create_mirror_view(P.part);
    auto hsets = Kokkos::create_mirror_view(P.sets);
    auto hepsp = Kokkos::create_mirror_view(P.epsp);
    Kokkos::deep_copy(hepsp, P.epsp);
    Kokkos::deep_copy(hx, P.x), Kokkos::deep_copy(hv, P.v), Kokkos::deep_copy(hm, P.m);
    Kokkos::deep_copy(hrho, P.rho), Kokkos::deep_copy(he, P.e), Kokkos::deep_copy(hh, P.h);
    Kokkos::deep_copy(hgid, P.gid), Kokkos::deep_copy(hmat, P.material);
    Kokkos::deep_copy(hpart, P.part), Kokkos::deep_copy(hsets, P.sets);
    const auto v0 = p.vec3("Initial Velocity");
    const InitialVelocityField field(p, model, &mesh == &model.mesh);
    const InitialStateFields state(p, model,
                                   &mesh == &model.mesh ? int(&b - mesh.blocks.data()) : -1, false);
    if (state.hasEnergy() && p.given("Initial Specific Energy"))
      p.fail(
          "both 'Initial Specific Energy' and 'Initial State Fields'/'Specific Energy' are "
          "given: give one");
    const double cslh = p.real("CSLH");
    const double eIn = p.real("Initial Specific Energy");
    if (eIn < 0 && eIn != -1)
      p.fail("'Initial Specific Energy' must be >= 0, or -1 for the EOS's E0");
    const double e0 = eIn >= 0 ? eIn : material.eos().initialEnergy();
    for (int e = 0; e < n; ++e) {
      const int i = first + e;
      const int node = b.connectivity[size_t(e)];
      double vol = spacing > 0 ? spacing * spacing * spacing : 0;
      if (volAttr >= 0 && spacing <= 0)
        vol = b.attributes[size_t(e) * b.attributeNames.size() + size_t(volAttr)];
      if (!(vol > 0) || !std::isfinite(vol) || !std::isfinite(material.density() * vol)) {
        std::ostringstream m;
        m << "particle " << e + 1 << " of block '" << what << "' has the volume " << vol << " ("
          << (volAttr >= 0 && spacing <= 0 ? "its Exodus attribute " + std::to_string(volAttr + 1) +
                                                 " '" + b.attributeNames[size_t(volAttr)] + "'"
                                           : std::string("'Spacing' cubed"))
          << "): a particle's volume and mass (density x volume) must be positive and finite";
        p.fail(m.str());
      }
      hx(i, 0) = mesh.x[size_t(node)], hx(i, 1) = mesh.y[size_t(node)];
      hx(i, 2) = mesh.z[size_t(node)];
      const auto vf = field.at({hx(i, 0), hx(i, 1), hx(i, 2)}, node);
      for (int d = 0; d < 3; ++d) hv(i, d) = v0[size_t(d)] + vf[size_t(d)];
      // The density field: the particle's density at the start, its mass that times its volume.
      hrho(i) = state.hasDensity() ? state.density(e) : material.density();
      hm(i) = hrho(i) * vol * massScale;
      he(i) = state.hasEnergy() ? state.energy(e) : e0;
      hepsp(i) = state.hasPlasticStrain() ? state.plasticStrain(e) : 0.0;
      hh(i) = cslh * std::cbrt(vol);
      hgid(i) = firstGid + e;
      hmat(i) = mat;
      hpart(i) = part;
      std::uint32_t bits = 1u << partBit;
      for (const auto& [bit, member] : sets)
        if (member[size_t(node)]) bits |= 1u << bit;
      hsets(i) = bits;
    }
    Kokkos::deep_copy(P.x, hx), Kokkos::deep_copy(P.v, hv), Kokkos::deep_copy(P.m, hm);
    Kokkos::deep_copy(P.rho, hrho), Kokkos::deep_copy(P.e, he), Kokkos::deep_copy(P.h, hh);
    Kokkos::deep_copy(P.gid, hgid), Kokkos::deep_copy(P.material, hmat);
    Kokkos::deep_copy(P.part, hpart), Kokkos::deep_copy(P.sets, hsets);
    Kokkos::deep_copy(P.epsp, hepsp);
    double h0max = 0;
    for (int e = 0; e < n; ++e) h0max = std::max(h0max, hh(first + e));
    sphSolver(model).noteInitialH(h0max);
    Kokkos::deep_copy(Kokkos::subview(P.h0, std::make_pair(first, first + n)),
                      Kokkos::subview(P.h, std::make_pair(first, first + n)));
    Kokkos::deep_copy(Kokkos::subview(P.x0, std::make_pair(first, first + n), Kokkos::ALL),
                      Kokkos::subview(P.x, std::make_pair(first, first + n), Kokkos::ALL));
    // The particles start at their material's temperature (theory.md eq. (26b)).
    Kokkos::deep_copy(Kokkos::subview(P.temperature, std::make_pair(first, first + n)),
                      material.initialTemperature());
    return firstGid;
  }

  Params p_;
};

}  // namespace

SHRIKE_REGISTER(Part, SphPart, "SPH",
                "Smoothed particles of constant mass (theory.md §2): from an Exodus SPHERE block "
                "or generated on a lattice; mass = density x volume, h0 = CSLH x spacing.")

}  // namespace shrike
