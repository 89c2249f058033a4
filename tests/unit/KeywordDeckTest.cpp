// LS-DYNA keyword decks, the format layer (issue 19 §1, core/io/KeywordDeck): fixed columns,
// free format, long format, comments, *TITLE, *PARAMETER and &references, *INCLUDE; and every
// malformed card an error naming the file, the line, the keyword and the field.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/Error.hpp"
#include "core/io/KeywordDeck.hpp"
#include "core/io/LsDynaImport.hpp"
#include "core/io/Exodus.hpp"
#include "core/Simulation.hpp"
#include "core/Parameters.hpp"
#include "tests/unit/SphVerificationUtil.hpp"

using namespace shrike;

namespace {

// Writes `text` as dir/name (this suite runs at 1 rank: no other rank writes).
std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The message of the InputError `f` throws ("" none).
// *NODE with the 8 corners of the unit cube at x0 along x (node ids 1-8, hex8 order).
std::string unitCubeNodes(double x0 = 0) {
  std::string nodes = "*NODE\n";
  const double c[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (int a = 0; a < 8; ++a) {
    char line[80];
    std::snprintf(line, sizeof line, "%8d%16.6f%16.6f%16.6f\n", a + 1, x0 + c[a][0], c[a][1],
                  c[a][2]);
    nodes += line;
  }
  return nodes;
}

std::string error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::vector<int> kNode = {8, 16, 16, 16, 8, 8};
const std::vector<std::string> kNodeNames = {"NID", "X", "Y", "Z", "TC", "RC"};

}  // namespace

// Fixed columns (the 8/16 of *NODE), blanks as defaults, free format with commas, the long
// format by '+' and by *KEYWORD long=y, comments ($ and $#), CRLF line ends and *TITLE; empty
// lines.
TEST(KeywordDeck, FixedFreeAndLongFormats) {
  const verification::ScratchDirectory dir("deck-formats");
  const std::string deck = write(dir, "deck.k",
                                 "$ a comment before the first keyword\r\n"
                                 "*KEYWORD\r\n"
                                 "*TITLE\r\n"
                                 "bird on plate\r\n"
                                 "*NODE\r\n"
                                 "$#   nid               x               y               z\r\n"
                                 "       1             1.5         -2.25e1                \r\n"
                                 "      22,3.0,4.0d-3,5,,\r\n"
                                 "*NODE +\n"
                                 "                   7                 0.5                   "
                                 "1                   2\n");
  const Deck d = readKeywordDeck(deck);
  EXPECT_EQ(d.title, "bird on plate");
  ASSERT_EQ(d.keywords.size(), 3u);
  EXPECT_EQ(d.keywords[0].name, "KEYWORD");
  const DeckKeyword& n = d.keywords[1];
  EXPECT_EQ(n.name, "NODE");
  EXPECT_EQ(n.line, 5);
  EXPECT_FALSE(n.longFormat);
  ASSERT_EQ(n.cards.size(), 2u);
  EXPECT_EQ(n.cards[0].line, 7);
  const DeckCard a(d, n, 0, kNode, kNodeNames);
  EXPECT_EQ(a.integer(0, -1), 1);
  EXPECT_EQ(a.real(1, 0), 1.5);
  EXPECT_EQ(a.real(2, 0), -22.5);
  EXPECT_TRUE(a.blank(3));
  EXPECT_EQ(a.real(3, 9.0), 9.0);
  EXPECT_EQ(a.where(2), deck + ":7: *NODE, card 1, field 'Y' (columns 25-40)");
  const DeckCard b(d, n, 1, kNode, kNodeNames);
  EXPECT_EQ(b.integer(0, -1), 22);
  EXPECT_EQ(b.real(1, 0), 3.0);
  EXPECT_EQ(b.real(2, 0), 4.0e-3);
  EXPECT_EQ(b.real(3, 0), 5.0);
  EXPECT_TRUE(b.blank(4));
  EXPECT_EQ(b.where(1), deck + ":8: *NODE, card 2, field 'X' (item 2)");
  const DeckKeyword& l = d.keywords[2];
  EXPECT_TRUE(l.longFormat);
  const DeckCard c(d, l, 0, kNode, kNodeNames);
  EXPECT_EQ(c.integer(0, -1), 7);
  EXPECT_EQ(c.real(1, 0), 0.5);
  EXPECT_EQ(c.real(2, 0), 1.0);
  EXPECT_EQ(c.real(3, 0), 2.0);
  EXPECT_EQ(c.where(3), deck + ":10: *NODE, card 1, field 'Z' (columns 61-80)");

  const std::string longDeck = write(dir, "long.k",
                                     "*KEYWORD long=y\n*NODE\n"
                                     "                   3                 1.0\n"
                                     "*NODE -\n       4     2.0\n");
  const Deck e = readKeywordDeck(longDeck);
  ASSERT_EQ(e.keywords.size(), 3u);
  EXPECT_TRUE(e.keywords[1].longFormat);
  EXPECT_EQ(DeckCard(e, e.keywords[1], 0, kNode, kNodeNames).real(1, 0), 1.0);
  EXPECT_FALSE(e.keywords[2].longFormat);
  EXPECT_EQ(DeckCard(e, e.keywords[2], 0, kNode, kNodeNames).real(1, 0), 2.0);
  EXPECT_TRUE(e.warnings.empty());

  // An empty line between two cards is skipped with a warning naming it (a card of defaults
  // is a line of spaces, read as a card); empty lines after a keyword's last card are not.
  const std::string gaps = write(dir, "gaps.k",
                                 "*NODE\n       1     1.0\n\n       2     2.0\n\n\n"
                                 "*NODE\n" +
                                     std::string(40, ' ') + "\n       3     3.0\n\n");
  const Deck g = readKeywordDeck(gaps);
  ASSERT_EQ(g.keywords.size(), 2u);
  EXPECT_EQ(g.keywords[0].cards.size(), 2u);
  EXPECT_EQ(g.keywords[1].cards.size(), 2u);
  ASSERT_EQ(g.warnings.size(), 1u);
  EXPECT_EQ(g.warnings[0], gaps +
                               ":3: an empty line inside *NODE was skipped (a card of default "
                               "values is a line of spaces)");
}

// *PARAMETER (R, I, C; fixed and free) and &name references (and -&name) in fields, in the
// main deck and in files it includes (relative paths, nested); *END ends a file.
TEST(KeywordDeck, ParametersAndIncludes) {
  const verification::ScratchDirectory dir("deck-include");
  write(dir, "parts/inner.k", "*NODE\n       5    &X0\n*END\n*NODE\nnot read after *END\n");
  write(dir, "parts/outer.k", "*INCLUDE\ninner.k\n*NODE\n       6   -&x0\n");
  const std::string deck = write(dir, "main.k",
                                 "*PARAMETER\n"
                                 "R x0      2.5       I n       12        C name    plate\n"
                                 "R rho, 7.85e-6\n"
                                 "*INCLUDE\nparts/outer.k\n"
                                 "*NODE\n      &n    &rho\n");
  const Deck d = readKeywordDeck(deck);
  EXPECT_EQ(d.numbers.at("X0"), 2.5);
  EXPECT_EQ(d.numbers.at("N"), 12.0);
  EXPECT_EQ(d.numbers.at("RHO"), 7.85e-6);
  EXPECT_EQ(d.texts.at("NAME"), "plate");
  ASSERT_EQ(d.keywords.size(), 3u);
  EXPECT_EQ(d.keywords[0].file, std::string(dir) + "/parts/inner.k");
  EXPECT_EQ(DeckCard(d, d.keywords[0], 0, kNode, kNodeNames).real(1, 0), 2.5);
  EXPECT_EQ(DeckCard(d, d.keywords[1], 0, kNode, kNodeNames).real(1, 0), -2.5);
  const DeckCard m(d, d.keywords[2], 0, kNode, kNodeNames);
  EXPECT_EQ(m.integer(0, 0), 12);
  EXPECT_EQ(m.real(1, 0), 7.85e-6);
  EXPECT_EQ(d.files.size(), 3u);
}

// Malformed decks: each message names the file and line, the keyword and, for a field, the
// card, the field's name and its columns.
TEST(KeywordDeck, MalformedDecksNameFileLineKeywordAndField) {
  const verification::ScratchDirectory dir("deck-errors");
  auto readError = [&](const std::string& name, const std::string& text) {
    const std::string path = write(dir, name, text);
    return error([&] { readKeywordDeck(path); });
  };
  auto fieldError = [&](const std::string& name, const std::string& text, int field,
                        bool integer = false) {
    const std::string path = write(dir, name, text);
    return error([&] {
      const Deck d = readKeywordDeck(path);
      const DeckCard c(d, d.keywords.back(), 0, kNode, kNodeNames);
      if (integer)
        c.integer(field, 0);
      else
        c.real(field, 0);
    });
  };
  const std::string D = std::string(dir) + "/";
  EXPECT_EQ(fieldError("nan.k", "*NODE\n       1     abc\n", 1),
            D + "nan.k:2: *NODE, card 1, field 'X' (columns 9-24): 'abc' is not a number");
  EXPECT_EQ(fieldError("int.k", "*NODE\n     1.5\n", 0, true),
            D + "int.k:2: *NODE, card 1, field 'NID' (columns 1-8): '1.5' is not an integer");
  EXPECT_EQ(fieldError("ref.k", "*PARAMETER\nR rho     1.0\n*NODE\n       1    &rh0\n", 1),
            D + "ref.k:4: *NODE, card 1, field 'X' (columns 9-24): '&rh0' names no *PARAMETER. "
                "Did you mean '&RHO'?");
  EXPECT_EQ(fieldError("wide.k",
                       "*NODE\n       1             1.0             2.0             3.0       0"
                       "       0  extra\n",
                       1),
            D + "wide.k:2: *NODE, card 1: text 'extra' beyond column 72, where the card's 6 "
                "field(s) end (a field in the wrong columns?)");
  EXPECT_EQ(fieldError("commas.k", "*NODE\n1,2,3,4,5,6,7\n", 1),
            D + "commas.k:2: *NODE, card 1: 7 comma-separated fields, the card has 6");
  EXPECT_EQ(fieldError("tab.k", "*NODE\n1\t2.0\n", 1),
            D + "tab.k:2: *NODE, card 1: a tab character; write fields with spaces (fixed "
                "columns) or commas (free format)");
  EXPECT_EQ(fieldError("missing.k", "*NODE\n", 1),
            D + "missing.k:1: *NODE: card 1 is missing (the keyword has 0 card(s))");
  EXPECT_EQ(readError("before.k", "       1     2.0\n*NODE\n"),
            D + "before.k:1: a data line before the first keyword (keyword lines start with '*')");
  EXPECT_EQ(readError("i10.k", "*NODE %\n"),
            D + "i10.k:1: *NODE %: the I10 (%) format is not supported; use the standard or the "
                "long (+) format");
  EXPECT_EQ(readError("after.k", "*NODE long\n"),
            D + "after.k:1: *NODE: unexpected text 'long' after the keyword (only '+' or '-' may "
                "follow it)");
  EXPECT_EQ(readError("star.k", "*\n"), D + "star.k:1: a '*' without a keyword name");
  EXPECT_EQ(readError("binary.k", std::string("*NODE\n\0\x01\x02", 9)),
            D + "binary.k:2: a NUL byte: this is not a text keyword deck");
  EXPECT_EQ(readError("expr.k", "*PARAMETER_EXPRESSION\nR a  2*b\n"),
            D + "expr.k:1: *PARAMETER_EXPRESSION is not supported: only *PARAMETER (R, I and C "
                "values) is");
  EXPECT_EQ(readError("twice.k", "*PARAMETER\nR a       1.0\nR a       2.0\n"),
            D + "twice.k:3: *PARAMETER: parameter 'A' is defined twice");
  EXPECT_EQ(readError("ptype.k", "*PARAMETER\nX a       1.0\n"),
            D + "ptype.k:2: *PARAMETER: 'X a' is not a parameter: write its type (R, I or C) "
                "then its name, e.g. 'R rho'");
  EXPECT_EQ(readError("pvalue.k", "*PARAMETER\nI n       1.5\n"),
            D + "pvalue.k:2: *PARAMETER: parameter 'N' = '1.5' is not an integer");
  EXPECT_EQ(readError("kwopt.k", "*KEYWORD long=q\n"),
            D + "kwopt.k:1: *KEYWORD: option 'long=q' is not supported: valid are long=y, long=s");
  EXPECT_EQ(
      readError("inc_missing.k", "*INCLUDE\nnowhere.k\n"),
      D + "inc_missing.k:2: *INCLUDE: cannot open '" + D + "nowhere.k': No such file or directory");
  EXPECT_EQ(readError("inc_path.k", "*INCLUDE_PATH\nsomewhere\n"),
            D + "inc_path.k:1: *INCLUDE_PATH is not supported: use *INCLUDE with the file's path");
  EXPECT_EQ(error([&] { readKeywordDeck(D + "absent.k"); }),
            "keyword deck '" + D + "absent.k': cannot open it: No such file or directory");
  EXPECT_EQ(error([&] { readKeywordDeck(std::string(dir)); }),
            "keyword deck '" + std::string(dir) + "': is a directory");
  // Circular inclusion: a includes b includes a.
  write(dir, "a.k", "*INCLUDE\nb.k\n");
  write(dir, "b.k", "*NODE\n*INCLUDE\na.k\n");
  const std::string circ = error([&] { readKeywordDeck(D + "a.k"); });
  EXPECT_NE(circ.find(D + "b.k:3: *INCLUDE: circular inclusion: "), std::string::npos) << circ;
  EXPECT_NE(circ.find("a.k -> " + std::filesystem::weakly_canonical(D + "b.k").string() + " -> "),
            std::string::npos)
      << circ;
}

// The importer (core/io/LsDynaImport): unknown keywords, fields without a Shrike counterpart,
// undefined ids and a missing end time are all listed in one error, each with its file, line,
// keyword and field; --ignore-unknown turns only the unknown keywords into warnings.
TEST(KeywordDeck, ImportListsEveryProblem) {
  const verification::ScratchDirectory dir("deck-import-errors");
  const std::string D = std::string(dir) + "/";
  const std::string deck = write(dir, "bad.k",
                                 "*KEYWORD\n"
                                 "*MAT_ELASTIC\n"
                                 "         1    2.7e-6      70.0       0.3       0.5\n"
                                 "*SECTION_SPH\n"
                                 "         1       1.2\n"
                                 "*PART\n"
                                 "ball\n"
                                 "         1         1         1         0         3\n"
                                 "*NODE\n"
                                 "       1             0.0             0.0             0.0\n"
                                 "*ELEMENT_SPH\n"
                                 "       1       1          2.7e-6\n"
                                 "       2       7          2.7e-6\n"
                                 "*DEFINE_TABLE\n"
                                 "         1\n"
                                 "*BOUNDARY_PRESCRIBED_MOTION_SET\n"
                                 "         1\n");
  const std::string e = error([&] { importKeywordDeck(deck, {}); });
  for (const std::string& part :
       {std::string("keyword deck '") + D + "bad.k': 6 problem(s):",
        D + "bad.k:3: *MAT_ELASTIC, card 1, field 'DA' (columns 41-50): given, but Shrike has no "
            "counterpart (axial damping (beams))",
        D + "bad.k:8: *PART, card 2, field 'PID' (columns 1-10): hourglass 3 is not defined "
            "(*HOURGLASS)",
        D + "bad.k:14: *DEFINE_TABLE: not understood",
        D + "bad.k:16: *BOUNDARY_PRESCRIBED_MOTION_SET: not understood",
        D + "bad.k:13: *ELEMENT_SPH, card 2, field 'PID' (columns 9-16): part 7 is not defined "
            "(*PART)",
        D + "bad.k: no *CONTROL_TERMINATION: its ENDTIM is the end time"})
    EXPECT_NE(e.find(part), std::string::npos) << e << "\n  lacks: " << part;
  ImportOptions o;
  o.ignoreUnknown = true;
  const std::string f = error([&] { importKeywordDeck(deck, o); });
  EXPECT_EQ(f.find("not understood"), std::string::npos) << f;
  EXPECT_NE(f.find("4 problem(s)"), std::string::npos) << f;

  // A good deck with an unknown keyword: with ignoreUnknown it imports, the keyword a warning.
  const std::string ok =
      write(dir, "ok.k",
            "*MAT_ELASTIC\n         1    2.7e-6      70.0       0.3\n"
            "*SECTION_SPH\n         1\n*PART\nball\n         1         1         1\n"
            "*NODE\n       1             0.0             0.0             0.0\n"
            "*ELEMENT_SPH\n       1       1          2.7e-6\n"
            "*CONTROL_TERMINATION\n      0.01\n*DATABASE_NODOUT\n  1.0e-4\n");
  EXPECT_NE(error([&] { importKeywordDeck(ok, {}); }).find("*DATABASE_NODOUT: not understood"),
            std::string::npos);
  const ImportedDeck d = importKeywordDeck(ok, o);
  ASSERT_EQ(d.warnings.size(), 2u);  // and the SPH viscosity's origin
  EXPECT_EQ(d.warnings[0], D + "ok.k:14: *DATABASE_NODOUT: not understood (ignored)");
  EXPECT_NE(d.warnings[1].find("b = Q1 = 1.5 and the linear a = Q2 = 0.06 (LS-DYNA's defaults"),
            std::string::npos)
      << d.warnings[1];
  ASSERT_EQ(d.mesh.blocks.size(), 1u);
  EXPECT_EQ(d.mesh.blocks[0].id, 1);
  EXPECT_EQ(d.mesh.blocks[0].name, "ball");
  EXPECT_EQ(d.mesh.blocks[0].type, ElementType::Sphere);
  EXPECT_DOUBLE_EQ(d.mesh.blocks[0].attributes[1], 1.0);  // volume = MASS / RO
  EXPECT_NE(d.xml.find("name=\"End Time\" type=\"double\""), std::string::npos);
}

// Solid and shell parts: a hex8 block of *MAT_PLASTIC_KINEMATIC spinning about z (OMEGA on its
// axis) and a shell of *MAT_ELASTIC with its section's thickness and NIP; the written model
// builds (Simulation setup) with those values.
TEST(KeywordDeck, SolidAndShellPartsBuild) {
  const verification::ScratchDirectory dir("deck-fe");
  const std::string deck =
      write(dir, "fe.k",
            "*MAT_PLASTIC_KINEMATIC_TITLE\nsteel\n"
            "         1   7.85e-6     210.0       0.3      0.25       1.0       1.0\n"
            "                          0.35\n"
            "*MAT_001\n         2    2.7e-6      70.0      0.33\n"
            "*SECTION_SOLID\n         1         1\n"
            "*SECTION_SHELL\n         2         2                   3\n"
            "       0.5       0.5       0.5       0.5\n"
            "*PART\nblock\n         1         1         1\nskin\n         2         2         2\n"
            "*NODE\n"
            "       1             0.0             0.0             0.0\n"
            "       2             1.0             0.0             0.0\n"
            "       3             1.0             1.0             0.0\n"
            "       4             0.0             1.0             0.0\n"
            "       5             0.0             0.0             1.0\n"
            "       6             1.0             0.0             1.0\n"
            "       7             1.0             1.0             1.0\n"
            "       8             0.0             1.0             1.0\n"
            "      11             0.0             0.0             3.0\n"
            "      12             1.0             0.0             3.0\n"
            "      13             1.0             1.0             3.0\n"
            "      14             0.0             1.0             3.0\n"
            "*ELEMENT_SOLID\n      10       1       1       2       3       4       5       6      "
            " 7       8\n"
            "*ELEMENT_SHELL\n      20       2      11      12      13      14\n"
            "*INITIAL_VELOCITY_GENERATION\n"
            "         1         2       2.0       1.0\n"
            "       0.5       0.5       0.0       0.0       0.0       1.0\n"
            "*CONTROL_TERMINATION\n     0.001\n");
  const std::string xml = writeImportedDeck(deck, std::string(dir) + "/out/fe", false);
  const MeshData m = readExodus(std::string(dir) + "/out/fe.e");
  ASSERT_EQ(m.blocks.size(), 2u);
  EXPECT_EQ(m.blocks[0].id, 1);
  EXPECT_EQ(m.blocks[0].type, ElementType::Hex8);
  EXPECT_EQ(m.blocks[0].elementIds, (std::vector<long long>{10}));
  EXPECT_EQ(m.blocks[1].id, 2);
  EXPECT_EQ(m.blocks[1].type, ElementType::Shell4);
  EXPECT_EQ(m.nodeIds[8], 11);
  Simulation sim(xml, verification::quietRun(std::string(dir) + "/run"));
  sim.setup();
  const Params steel = sim.model().input.sublist("Materials").sublist("steel");
  EXPECT_EQ(steel.string("Type"), "Elastic-Plastic");
  EXPECT_EQ(steel.real("Yield Stress"), 0.25);
  EXPECT_EQ(steel.real("Erosion Plastic Strain"), 0.35);
  const Params block = sim.model().input.sublist("Parts").sublist("block");
  EXPECT_EQ(block.vec3("Initial Velocity"), (std::array<double, 3>{1, 0, 0}));
  EXPECT_EQ(block.vec3("Initial Angular Velocity"), (std::array<double, 3>{0, 0, 2}));
  EXPECT_EQ(block.vec3("Rotation Center"), (std::array<double, 3>{0.5, 0.5, 0}));
  const Params skin = sim.model().input.sublist("Parts").sublist("skin");
  EXPECT_EQ(skin.string("Material"), "mat_2");
  EXPECT_EQ(skin.real("Thickness"), 0.5);
  EXPECT_EQ(skin.integer("Integration Points"), 3);
  ASSERT_EQ(sim.model().elements.size(), 2u);
  EXPECT_EQ(sim.model().elements[1].thickness, 0.5);
}

// Rigid parts (*MAT_RIGID fixed in space, and free with held directions), a part set for the
// initial velocity (STYP 1), a node set and a single-node constraint, and the history interval.
TEST(KeywordDeck, RigidPartsSetsAndConstraints) {
  const verification::ScratchDirectory dir("deck-rigid");
  std::string nodes, solids;
  for (int b = 0; b < 3; ++b) {  // three unit cubes, 2 mm apart along x
    const double x0 = 3.0 * b;
    const double c[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                            {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    std::string conn;
    for (int a = 0; a < 8; ++a) {
      char line[80];
      std::snprintf(line, sizeof line, "%8d%16.6f%16.6f%16.6f\n", 10 * b + a + 1, x0 + c[a][0],
                    c[a][1], c[a][2]);
      nodes += line;
      std::snprintf(line, sizeof line, "%8d", 10 * b + a + 1);
      conn += line;
    }
    char head[32];
    std::snprintf(head, sizeof head, "%8d%8d", 100 + b, b + 1);
    solids += head + conn + "\n";
  }
  const std::string deck =
      write(dir, "rigid.k",
            "*MAT_RIGID_TITLE\nwall\n         1   7.85e-6     210.0       0.3\n       1.0         "
            "7         7\n"
            "*MAT_020\n         2   7.85e-6\n       1.0         3         4\n"
            "*MAT_ELASTIC\n         3    2.7e-6      70.0       0.3\n"
            "*SECTION_SOLID\n         1\n"
            "*PART\nwall\n         1         1         1\nshot\n         2         1         2\n"
            "block\n         3         1         3\n"
            "*NODE\n" +
                nodes + "*ELEMENT_SOLID\n" + solids +
                "*SET_PART_LIST\n         5\n         2         3\n"
                "*SET_NODE_LIST_TITLE\nbase\n         7\n        21        22\n"
                "*BOUNDARY_SPC_SET\n         7         0         0         0         1\n"
                "*BOUNDARY_SPC_NODE\n        25         0         1         0         0\n"
                "*INITIAL_VELOCITY_GENERATION\n         5         1       0.0      -2.0\n"
                "       0.0       0.0       0.0       0.0       0.0       0.0\n"
                "*CONTROL_TERMINATION\n     0.001\n*DATABASE_GLSTAT\n    1.0e-4\n");
  const std::string xml = writeImportedDeck(deck, std::string(dir) + "/out/rigid", false);
  Simulation sim(xml, verification::quietRun(std::string(dir) + "/run"));
  sim.setup();
  const Params in = sim.model().input;
  EXPECT_EQ(in.sublist("Materials").sublist("wall").string("Type"), "Rigid");
  EXPECT_EQ(in.sublist("Materials").sublist("mat_2").string("Type"), "Rigid");
  const Params parts = in.sublist("Parts");
  EXPECT_EQ(parts.sublist("wall").sublist("Rigid Body").string("Motion"), "Prescribed");
  EXPECT_EQ(parts.sublist("wall").vec3("Initial Velocity"), (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(parts.sublist("shot").sublist("Rigid Body").string("Motion"), "Free");
  // CON1 = 3 (z) and CON2 = 4 (x, y): held directions of the free body.
  EXPECT_EQ(parts.sublist("shot").sublist("Rigid Body").strings("Constrained Translations"),
            (std::vector<std::string>{"Z"}));
  EXPECT_EQ(parts.sublist("shot").sublist("Rigid Body").strings("Constrained Rotations"),
            (std::vector<std::string>{"X", "Y"}));
  EXPECT_EQ(parts.sublist("shot").vec3("Initial Velocity"), (std::array<double, 3>{-2, 0, 0}));
  EXPECT_EQ(parts.sublist("block").vec3("Initial Velocity"), (std::array<double, 3>{-2, 0, 0}));
  EXPECT_EQ(in.sublist("Output").real("History Interval"), 1e-4);
  const Params bcs = in.sublist("Boundary Conditions");
  EXPECT_EQ(bcs.sublist("spc_1").string("Set"), "base");
  EXPECT_FALSE(bcs.sublist("spc_1").boolean("X"));
  EXPECT_TRUE(bcs.sublist("spc_1").boolean("Z"));
  EXPECT_EQ(bcs.sublist("spc_2").string("Set"), "spc_node_25");
  EXPECT_TRUE(bcs.sublist("spc_2").boolean("X"));
  EXPECT_FALSE(bcs.sublist("spc_2").boolean("Y"));
  const MeshData m = readExodus(std::string(dir) + "/out/rigid.e");
  ASSERT_EQ(m.nodeSets.size(), 2u);
  EXPECT_EQ(m.nodeSets[1].id, 7);
  EXPECT_EQ(m.nodeSets[1].name, "base");
  EXPECT_EQ(m.nodeSets[1].nodes.size(), 2u);
  EXPECT_EQ(m.nodeSets[0].name, "spc_node_25");
  EXPECT_EQ(m.nodeSets[0].id, 8);
  // A fixed rigid part cannot take an initial velocity.
  const std::string bad =
      write(dir, "moving_wall.k",
            "*MAT_RIGID\n         1   7.85e-6\n       1.0         7         7\n"
            "*SECTION_SOLID\n         1\n*PART\nwall\n         1         1         1\n"
            "*NODE\n" +
                nodes + "*ELEMENT_SOLID\n" + solids.substr(0, 81) +
                "*INITIAL_VELOCITY_GENERATION\n         1         2       0.0       1.0\n"
                "       0.0       0.0       0.0       0.0       0.0       0.0\n"
                "*CONTROL_TERMINATION\n     0.001\n");
  const std::string e = error([&] { importKeywordDeck(bad, {}); });
  EXPECT_NE(e.find("part 1 is a rigid body whose motion is prescribed (its *MAT_RIGID's "
                   "constraints, *BOUNDARY_PRESCRIBED_MOTION_RIGID): it cannot have an initial "
                   "velocity"),
            std::string::npos)
      << e;
}

// The second subset, as the model sees it: a *MAT_NULL bird with *EOS_GRUNEISEN (E0 per unit
// reference volume becomes the specific E0), a Johnson-Cook block whose E and PR follow from G
// and its *EOS_LINEAR_POLYNOMIAL's C1, a stiffness hourglass, the SPH viscosity from the bird's
// *HOURGLASS Q1 Q2, TSSFAC, FORM, MAXV, and a contact of the bird on the block.
TEST(KeywordDeck, MaterialsEquationsOfStateControlsAndContacts) {
  const verification::ScratchDirectory dir("deck-second");
  std::string nodes = unitCubeNodes();
  nodes += "      21             0.5             0.5             2.0\n";
  const std::string deck = write(
      dir, "second.k",
      "*MAT_NULL_TITLE\nbird\n         1    1.0e-6      -0.5\n"
      "*EOS_GRUNEISEN\n         1    1500.0      2.56                           0.5       0.0"
      "    2.0e-6\n"
      "*MAT_JOHNSON_COOK_TITLE\nti\n         2   4.43e-6      41.9\n"
      "     1.098     1.092      0.93     0.014                              0.001\n"
      "       0.0      -2.0       1.0       0.0     -0.09      0.27      0.48     0.014\n"
      "       0.0                          0.01\n"
      "*EOS_LINEAR_POLYNOMIAL\n         2       0.0     110.0\n"
      "*HOURGLASS\n         1         4      0.05\n         2         1       0.1         0"
      "       1.0       0.5\n"
      "*SECTION_SPH\n         1       1.3\n*SECTION_SOLID\n         2\n"
      "*PART\nbird\n         1         1         1         1         2\n"
      "block\n         2         2         2         2         1\n" +
          nodes +
          "*ELEMENT_SOLID\n      10       2       1       2       3       4       5       6"
          "       7       8\n"
          "*ELEMENT_SPH\n      21       1          1.0e-6\n"
          "*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID\n         7hit\n"
          "         1         2         3         3\n"
          "       0.3       0.2       0.0       0.0      10.0\n       2.0\n         1      0.05\n"
          "*CONTROL_TIMESTEP\n       0.0       0.6\n"
          "*CONTROL_SPH\n         1         0    1.0e20         3       150         1       0.0"
          "     500.0\n"
          "*CONTROL_TERMINATION\n     0.001\n*DATABASE_GLSTAT\n    1.0e-3\n"
          "*DATABASE_RCFORC\n    1.0e-4\n");
  ImportOptions o;
  const ImportedDeck d = importKeywordDeck(deck, o);
  const std::string xml = writeImportedDeck(deck, std::string(dir) + "/out/second", false);
  Simulation sim(xml, verification::quietRun(std::string(dir) + "/run"));
  sim.setup();
  const Params in = sim.model().input;
  const Params bird = in.sublist("Materials").sublist("bird");
  EXPECT_EQ(bird.string("Type"), "Fluid");
  EXPECT_EQ(bird.real("Pressure Cutoff"), -0.5);
  EXPECT_EQ(bird.sublist("EOS").string("Type"), "Mie-Gruneisen");
  EXPECT_EQ(bird.sublist("EOS").real("S1"), 2.56);
  EXPECT_EQ(bird.sublist("EOS").real("Gamma0"), 0.5);
  EXPECT_DOUBLE_EQ(bird.sublist("EOS").real("E0"), 2.0);  // 2e-6 per mm^3 / 1e-6 kg/mm^3
  const Params ti = in.sublist("Materials").sublist("ti");
  EXPECT_EQ(ti.string("Type"), "Johnson-Cook");
  // K = C1 = 110, G = 41.9: E = 9KG/(3K+G), nu = (3K-2G)/(2(3K+G)).
  EXPECT_DOUBLE_EQ(ti.real("Young's Modulus"), 9 * 110.0 * 41.9 / (3 * 110.0 + 41.9));
  EXPECT_DOUBLE_EQ(ti.real("Poisson's Ratio"), (330.0 - 83.8) / (2 * (330.0 + 41.9)));
  EXPECT_EQ(ti.real("Pressure Cutoff"), -2.0);
  EXPECT_EQ(ti.real("D3"), 0.48);
  EXPECT_EQ(ti.real("Minimum Failure Strain"), 0.01);
  EXPECT_EQ(ti.sublist("EOS").string("Type"), "Linear Polynomial");
  const Params block = in.sublist("Parts").sublist("block");
  EXPECT_EQ(block.string("Hourglass Type"), "Stiffness");
  EXPECT_EQ(block.real("Hourglass Coefficient"), 0.05);
  EXPECT_EQ(in.sublist("Parts").sublist("bird").real("Max Velocity"), 500.0);
  EXPECT_EQ(in.sublist("SPH").real("Quadratic Viscosity"), 1.0);
  EXPECT_EQ(in.sublist("SPH").real("Linear Viscosity"), 0.5);
  EXPECT_EQ(in.sublist("SPH").string("Form"), "Renormalized");
  EXPECT_DOUBLE_EQ(in.sublist("Time").real("Time Step Scale"), 0.6 / 0.9);
  EXPECT_EQ(in.sublist("Output").real("History Interval"), 1e-4);  // RCFORC's, the smaller
  const Params hit = in.sublist("Contacts").sublist("hit");
  EXPECT_EQ(hit.string("Type"), "Particles to Surface");
  EXPECT_EQ(hit.strings("Master Parts"), (std::vector<std::string>{"block"}));
  EXPECT_EQ(hit.real("Static Friction"), 0.3);
  EXPECT_EQ(hit.real("Dynamic Friction"), 0.2);
  EXPECT_EQ(hit.real("Damping"), 0.1);
  EXPECT_DOUBLE_EQ(hit.real("Penalty Scale"), 0.2);
  EXPECT_EQ(hit.real("Soft Scale"), 0.05);
  // Warned: the Gruneisen energy term, the SPH viscosity's origin, RCFORC's interval.
  std::string all;
  for (const auto& w : d.warnings) all += w + "\n";
  EXPECT_NE(all.find("Shrike's Gruneisen energy term is (GAMAO + A mu) rho e"), std::string::npos)
      << all;
  EXPECT_NE(all.find("b = Q1 = 1 and the linear a = Q2 = 0.5"), std::string::npos) << all;
  EXPECT_NE(all.find("*DATABASE_RCFORC's DT 0.0001 is below *DATABASE_GLSTAT's 0.001"),
            std::string::npos)
      << all;
}

// A prescribed rotation (the fan's): a rigid cube with its translations and y, z rotations
// constrained (CMO 1, CON1 7, CON2 5) turning about x by *BOUNDARY_PRESCRIBED_MOTION_RIGID with a
// ramped curve: Angular Velocity SF x the plateau, the ramp time, the axis through the centre
// of mass. A curve of another shape, and a free degree of freedom, are errors.
TEST(KeywordDeck, PrescribedRigidRotation) {
  const verification::ScratchDirectory dir("deck-spin");
  std::string nodes = unitCubeNodes(2);
  auto deck = [&](const std::string& con, const std::string& curve) {
    return "*MAT_RIGID\n         1   7.85e-6     210.0       0.3\n" + con +
           "*SECTION_SOLID\n         1\n*PART\nrotor\n         1         1         1\n" + nodes +
           "*ELEMENT_SOLID\n      10       1       1       2       3       4       5       6"
           "       7       8\n"
           "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n         1         5         0         3       2.0\n"
           "*DEFINE_CURVE\n         3\n" +
           curve + "*CONTROL_TERMINATION\n     0.001\n";
  };
  const std::string ramp =
      "                 0.0                 0.0\n"
      "                 0.5                 1.5\n"
      "                10.0                 1.5\n";
  const std::string good = write(dir, "spin.k", deck("       1.0         7         5\n", ramp));
  const std::string xml = writeImportedDeck(good, std::string(dir) + "/out/spin", false);
  Simulation sim(xml, verification::quietRun(std::string(dir) + "/run"));
  sim.setup();
  const Params rb = sim.model().input.sublist("Parts").sublist("rotor").sublist("Rigid Body");
  EXPECT_EQ(rb.string("Motion"), "Prescribed");
  EXPECT_EQ(rb.real("Angular Velocity"), 3.0);
  EXPECT_EQ(rb.real("Ramp Time"), 0.5);
  EXPECT_EQ(rb.vec3("Axis"), (std::array<double, 3>{1, 0, 0}));
  const auto centre = rb.vec3("Center");
  EXPECT_EQ(centre[0], 0.0);  // the axis' point nearest the origin
  EXPECT_NEAR(centre[1], 0.5, 1e-14);
  EXPECT_NEAR(centre[2], 0.5, 1e-14);
  const std::string wavy = write(dir, "wavy.k",
                                 deck("       1.0         7         5\n",
                                      "                 0.0                 0.0\n"
                                      "                 0.5                 1.5\n"
                                      "                10.0                 1.0\n"));
  EXPECT_NE(error([&] {
              importKeywordDeck(wavy, {});
            }).find("is not a shape Shrike's prescribed motion takes"),
            std::string::npos);
  const std::string loose = write(dir, "loose.k", deck("       1.0         7         3\n", ramp));
  EXPECT_NE(error([&] { importKeywordDeck(loose, {}); })
                .find("nor prescribed (*BOUNDARY_PRESCRIBED_MOTION_RIGID): ry; Shrike's "
                      "prescribed rigid body has its whole motion given"),
            std::string::npos);
}

// *INITIAL_VELOCITY on a node set (the hex8's nodes) and *INITIAL_VELOCITY_NODE on one
// particle become nodal variables of the mesh and the parts' 'Variables' fields: the results'
// first frame holds those velocities at those nodes, zero elsewhere. Two velocities for one
// node, and a node velocity on a rigid part, are errors.
TEST(KeywordDeck, InitialVelocitiesByNode) {
  const verification::ScratchDirectory dir("deck-nodev");
  std::string nodes = unitCubeNodes();
  nodes +=
      "      21             0.5             0.5             3.0\n"
      "      22             0.5             0.5             4.0\n";
  auto deck = [&](const std::string& mat, const std::string& extra) {
    return mat +
           "*MAT_ELASTIC\n         2    2.7e-6      70.0       0.3\n"
           "*SECTION_SOLID\n         1\n*SECTION_SPH\n         2\n"
           "*PART\nbrick\n         1         1         1\nballs\n         2         2         2\n" +
           nodes +
           "*ELEMENT_SOLID\n      10       1       1       2       3       4       5       6"
           "       7       8\n"
           "*ELEMENT_SPH\n      21       2          2.7e-6\n      22       2          2.7e-6\n"
           "*SET_NODE_LIST\n         4\n         1         2         3         4         5"
           "         6         7         8\n"
           "*INITIAL_VELOCITY\n         4\n       0.0       0.0      -3.0\n"
           "*INITIAL_VELOCITY_NODE\n        21       1.0       2.0       3.0\n" +
           extra + "*CONTROL_TERMINATION\n    1.0e-5\n*DATABASE_BINARY_D3PLOT\n    1.0e-5\n";
  };
  const std::string good =
      write(dir, "nodev.k", deck("*MAT_ELASTIC\n         1    2.7e-6      70.0       0.3\n", ""));
  const std::string xml = writeImportedDeck(good, std::string(dir) + "/out/nodev", false);
  std::string results;
  {
    Simulation sim(xml, verification::quietRun(std::string(dir) + "/run"));
    sim.setup();
    EXPECT_EQ(sim.model()
                  .input.sublist("Parts")
                  .sublist("balls")
                  .sublist("Initial Velocity Field")
                  .string("Type"),
              "Variables");
    sim.run();
    results = sim.resultsFile();
  }
  const MeshData m = readExodus(results);
  const auto v = readExodusNodalVariables(results, {"VELX", "VELY", "VELZ"}, 1);
  int checked = 0;
  for (size_t i = 0; i < m.nodeIds.size(); ++i) {
    const long long id = m.nodeIds[i];
    const std::array<double, 3> want = id <= 8    ? std::array<double, 3>{0, 0, -3}
                                       : id == 21 ? std::array<double, 3>{1, 2, 3}
                                                  : std::array<double, 3>{0, 0, 0};
    for (int d = 0; d < 3; ++d) EXPECT_EQ(v[size_t(d)][i], want[size_t(d)]) << "node " << id;
    ++checked;
  }
  EXPECT_EQ(checked, 10);
  const std::string twice = write(dir, "twice.k",
                                  deck("*MAT_ELASTIC\n         1    2.7e-6      70.0       0.3\n",
                                       "*INITIAL_VELOCITY_NODE\n         3       1.0\n"));
  EXPECT_NE(error([&] {
              importKeywordDeck(twice, {});
            }).find("node 3 already has another initial velocity"),
            std::string::npos);
  const std::string rigid = write(dir, "rigid.k", deck("*MAT_RIGID\n         1   7.85e-6\n", ""));
  EXPECT_NE(error([&] {
              importKeywordDeck(rigid, {});
            }).find("rigid part 1 has nodes with an *INITIAL_VELOCITY(_NODE)"),
            std::string::npos);
}

// *SET_SEGMENT as a contact's master (MSTYP 0): the segment (the hex8's top face, its nodes
// given from another corner) becomes a side set of the mesh on that element's side 6, and the
// contact's 'Master Side Sets'; the model builds with it.
TEST(KeywordDeck, SegmentSetMaster) {
  const verification::ScratchDirectory dir("deck-segment");
  std::string nodes = unitCubeNodes();
  nodes += "      21             0.5             0.5             3.0\n";
  const std::string deck =
      write(dir, "segment.k",
            "*MAT_ELASTIC\n         1    2.7e-6      70.0       0.3\n"
            "*SECTION_SOLID\n         1\n*SECTION_SPH\n         2\n"
            "*PART\nbrick\n         1         1         1\nball\n         2         2         1\n" +
                nodes +
                "*ELEMENT_SOLID\n      10       1       1       2       3       4       5       6"
                "       7       8\n"
                "*ELEMENT_SPH\n      21       2          2.7e-6\n"
                "*SET_SEGMENT_TITLE\ntop\n         7\n         6         7         8         5\n"
                "*CONTACT_AUTOMATIC_NODES_TO_SURFACE\n         2         7         3         0\n"
                "       0.0\n       1.0\n         1\n"
                "*CONTROL_TERMINATION\n    1.0e-5\n");
  const std::string xml = writeImportedDeck(deck, std::string(dir) + "/out/segment", false);
  const MeshData m = readExodus(std::string(dir) + "/out/segment.e");
  ASSERT_EQ(m.sideSets.size(), 1u);
  EXPECT_EQ(m.sideSets[0].id, 7);
  EXPECT_EQ(m.sideSets[0].name, "top");
  EXPECT_EQ(m.sideSets[0].elements, (std::vector<int>{0}));
  EXPECT_EQ(m.sideSets[0].sides, (std::vector<int>{6}));
  Simulation sim(xml, verification::quietRun(std::string(dir) + "/run"));
  sim.setup();
  const Params contact = sim.model().input.sublist("Contacts").sublist("contact_1");
  EXPECT_EQ(contact.string("Type"), "Particles to Surface");
  EXPECT_EQ(contact.strings("Master Side Sets"), (std::vector<std::string>{"top"}));
  EXPECT_EQ(contact.strings("Slave Parts"), (std::vector<std::string>{"ball"}));
}

// Element sets as contact surfaces (STYP 1): a *SET_SHELL_LIST_GENERATE's shells become a side
// set on their side 1 (the master); a *SET_SOLID's solids one on their faces on the exterior of
// the part, the face the two bricks share left out (the slave). The model builds with them; a
// missing element, a missing set and a set no contact uses are reported.
TEST(KeywordDeck, ElementSetSurfaces) {
  const verification::ScratchDirectory dir("deck-element-sets");
  std::string nodes = unitCubeNodes();
  for (int a = 0; a < 4; ++a) {  // the second brick's top (nodes 9-12 above 5-8)
    const double c[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    char line[80];
    std::snprintf(line, sizeof line, "%8d%16.6f%16.6f%16.6f\n", 9 + a, c[a][0], c[a][1], 2.0);
    nodes += line;
  }
  nodes +=  // the plate below the bricks: shells 30 and 31
      "      21            -1.0            -1.0            -0.5\n"
      "      22             0.5            -1.0            -0.5\n"
      "      23             2.0            -1.0            -0.5\n"
      "      24            -1.0             2.0            -0.5\n"
      "      25             0.5             2.0            -0.5\n"
      "      26             2.0             2.0            -0.5\n";
  auto deck = [&](const std::string& sets, const std::string& contact) {
    return "*MAT_ELASTIC\n         1    2.7e-6      70.0       0.3\n"
           "*SECTION_SOLID\n         1\n*SECTION_SHELL\n         2         2\n       0.1\n"
           "*PART\nbricks\n         1         1         1\nplate\n         2         2         "
           "1\n" +
           nodes +
           "*ELEMENT_SOLID\n"
           "      10       1       1       2       3       4       5       6       7       8\n"
           "      11       1       5       6       7       8       9      10      11      12\n"
           "*ELEMENT_SHELL\n      30       2      21      22      25      24\n"
           "      31       2      22      23      26      25\n" +
           sets + contact + "*CONTROL_TERMINATION\n    1.0e-5\n";
  };
  const std::string sets =
      "*SET_SOLID_TITLE\nlower\n         4\n        10\n"
      "*SET_SHELL_LIST_GENERATE\n         5\n        30        31\n";
  const std::string contact =
      "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE\n         4         5"
      "         1         1\n       0.0\n       1.0\n";
  const std::string good = write(dir, "good.k", deck(sets, contact));
  const std::string xml = writeImportedDeck(good, std::string(dir) + "/out/good", false);
  const MeshData m = readExodus(std::string(dir) + "/out/good.e");
  ASSERT_EQ(m.sideSets.size(), 2u);
  EXPECT_EQ(m.sideSets[0].id, 4);
  EXPECT_EQ(m.sideSets[0].name, "lower");
  EXPECT_EQ(m.sideSets[0].elements, (std::vector<int>(5, 0)));  // brick 10 is the block's first
  EXPECT_EQ(m.sideSets[0].sides, (std::vector<int>{1, 2, 3, 4, 5}));  // not side 6, the shared
  EXPECT_EQ(m.sideSets[1].id, 5);
  EXPECT_EQ(m.sideSets[1].name, "shell_set_5");
  EXPECT_EQ(m.sideSets[1].elements, (std::vector<int>{2, 3}));
  EXPECT_EQ(m.sideSets[1].sides, (std::vector<int>{1, 1}));
  Simulation sim(xml, verification::quietRun(std::string(dir) + "/run"));
  sim.setup();
  const Params c = sim.model().input.sublist("Contacts").sublist("contact_1");
  EXPECT_EQ(c.string("Type"), "Nodes to Surface");
  EXPECT_EQ(c.strings("Slave Side Sets"), (std::vector<std::string>{"lower"}));
  EXPECT_EQ(c.strings("Master Side Sets"), (std::vector<std::string>{"shell_set_5"}));
  EXPECT_TRUE(c.boolean("Symmetric"));

  const std::string missing = write(
      dir, "missing.k",
      deck("*SET_SOLID\n         4\n        10        12\n*SET_SOLID\n         6\n        11\n",
           "*CONTACT_AUTOMATIC_NODES_TO_SURFACE\n         4         7         1         1\n"
           "       0.0\n       1.0\n"));
  const std::string e = error([&] { importKeywordDeck(missing, {}); });
  EXPECT_NE(e.find(": solid 12 is not an element of the deck (*ELEMENT_SOLID)"), std::string::npos)
      << e;
  EXPECT_NE(e.find(": master shell set 7 is not defined (*SET_SHELL_LIST, or *SET_SOLID)"),
            std::string::npos)
      << e;
  const std::string unused =
      write(dir, "unused.k", deck(sets + "*SET_SHELL_LIST\n         8\n        30\n", contact));
  const ImportedDeck d = importKeywordDeck(unused, {});
  bool warned = false;
  for (const std::string& w : d.warnings)
    warned = warned || w.find("shell set 8 is not a contact's surface (STYP 1): not used") !=
                           std::string::npos;
  EXPECT_TRUE(warned);
}

// *EOS_TABULATED (the alias EOS_009) for an SPH fluid: its four points (a blank EV5 ends the
// table; cards left out are blank), GAMA and E0 / RO become a Tabulated EOS; a Johnson-Cook solid
// with a blank E takes its bulk modulus from the table's slope at eps = 0 (2 / 0.02 = 100 GPa). The
// model builds.
TEST(KeywordDeck, TabulatedEos) {
  const verification::ScratchDirectory dir("deck-tabulated");
  std::string nodes = unitCubeNodes();
  nodes += "      21             0.5             0.5             3.0\n";
  auto row = [](std::vector<std::string> v) {
    std::string r;
    for (const std::string& x : v) r += std::string(16 - x.size(), ' ') + x;
    return r + "\n";
  };
  const std::string blank = std::string(80, ' ') + "\n";
  const std::string table =
      "         1       0.5    2.0e-6\n" + row({"0.01", "0.0", "-0.02", "-0.1"}) + blank +
      row({"-0.2", "0.0", "2.0", "15.0"}) + blank + row({"0.0", "1.0", "1.0", "2.0"}) + blank;
  const std::string deck =
      write(dir, "tabulated.k",
            "*MAT_NULL\n         1    1.0e-6\n*EOS_009\n" + table +
                "*MAT_JOHNSON_COOK\n         2   4.43e-6      41.9\n"
                "     1.098     1.092      0.93     0.014                              0.001\n"
                "       0.0      -2.0       1.0       0.0     -0.09      0.27      0.48     0.014\n"
                "       0.0                          0.01\n"
                "*EOS_TABULATED\n" +
                std::string("         2") + table.substr(10) +
                "*SECTION_SOLID\n         1\n*SECTION_SPH\n         2\n"
                "*PART\nblock\n         1         1         2         2\nbird\n         2         2"
                "         1         1\n" +
                nodes +
                "*ELEMENT_SOLID\n      10       1       1       2       3       4       5       6"
                "       7       8\n*ELEMENT_SPH\n      21       2          1.0e-6\n"
                "*CONTROL_TERMINATION\n    1.0e-5\n");
  const std::string xml = writeImportedDeck(deck, std::string(dir) + "/out/tabulated", false);
  Simulation sim(xml, verification::quietRun(std::string(dir) + "/run"));
  sim.setup();
  const Params mats = sim.model().input.sublist("Materials");
  const Params eos = mats.sublist("mat_1").sublist("EOS");
  EXPECT_EQ(eos.string("Type"), "Tabulated");
  EXPECT_EQ(eos.reals("Volumetric Strains"), (std::vector<double>{0.01, 0, -0.02, -0.1}));
  EXPECT_EQ(eos.reals("Cold Pressures"), (std::vector<double>{-0.2, 0, 2, 15}));
  EXPECT_EQ(eos.reals("Thermal Terms"), (std::vector<double>{0, 1, 1, 2}));
  EXPECT_EQ(eos.real("Gamma"), 0.5);
  EXPECT_DOUBLE_EQ(eos.real("E0"), 2.0);  // 2e-6 per mm^3 / 1e-6 kg/mm^3
  const Params jc = mats.sublist("mat_2");
  const double K = 100, G = 41.9;
  EXPECT_DOUBLE_EQ(jc.real("Young's Modulus"), 9 * K * G / (3 * K + G));
  EXPECT_EQ(jc.sublist("EOS").string("Type"), "Tabulated");
  // A value past the table's end is refused, naming the field.
  const std::string past = write(dir, "past.k",
                                 "*MAT_NULL\n         1    1.0e-6\n*EOS_TABULATED\n         1\n" +
                                     row({"0.0", "-0.1"}) + blank + row({"0.0", "1.0", "3.0"}));
  const std::string e = error([&] { importKeywordDeck(past, {}); });
  EXPECT_NE(e.find("*EOS_TABULATED, card 4, field 'C3' (columns 33-48): the table ends at point 2 "
                   "(EV3 is blank): C3 has no point"),
            std::string::npos)
      << e;
}

// *MAT_024 with its hardening curve: LCSS's points (scaled by SFA and SFO) become the
// 'Plastic Strains' and 'Yield Stresses' of a Piecewise-Linear Plastic material; with EPS/ES
// points those. The model builds with them.
TEST(KeywordDeck, PiecewiseLinearHardeningCurve) {
  const verification::ScratchDirectory dir("deck-plp");
  std::string nodes = unitCubeNodes();
  auto deck = [&](const std::string& mat) {
    return mat + "*SECTION_SOLID\n         1\n*PART\nbar\n         1         1         1\n" +
           nodes +
           "*ELEMENT_SOLID\n      10       1       1       2       3       4       5       6"
           "       7       8\n*CONTROL_TERMINATION\n    1.0e-5\n";
  };
  const std::string curve =
      write(dir, "curve.k",
            deck("*MAT_PIECEWISE_LINEAR_PLASTICITY\n         1   7.85e-6     210.0       0.3\n"
                 "       0.0       0.0         4\n"
                 "*DEFINE_CURVE\n         4         0       1.0       2.0\n"
                 "                 0.0                0.15\n"
                 "                 0.1                0.20\n"
                 "                 0.5                0.25\n"));
  const std::string xml = writeImportedDeck(curve, std::string(dir) + "/out/curve", false);
  Simulation sim(xml, verification::quietRun(std::string(dir) + "/run"));
  sim.setup();
  const Params m = sim.model().input.sublist("Materials").sublist("mat_1");
  EXPECT_EQ(m.string("Type"), "Piecewise-Linear Plastic");
  EXPECT_EQ(m.reals("Plastic Strains"), (std::vector<double>{0, 0.1, 0.5}));
  EXPECT_EQ(m.reals("Yield Stresses"), (std::vector<double>{0.3, 0.4, 0.5}));  // SFO 2
  const std::string points = write(dir, "points.k",
                                   deck("*MAT_024\n         1   7.85e-6     210.0       0.3\n"
                                        "          \n"
                                        "       0.0      0.05\n"
                                        "      0.25       0.3\n"));
  const ImportedDeck d = importKeywordDeck(points, {});
  EXPECT_NE(d.xml.find("name=\"Plastic Strains\" type=\"Array(double)\""), std::string::npos)
      << d.xml;
  EXPECT_NE(d.xml.find("Piecewise-Linear Plastic"), std::string::npos);
}
