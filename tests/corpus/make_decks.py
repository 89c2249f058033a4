#!/usr/bin/env python3
"""Writes the malformed-deck corpus tests/inputs/decks/NNN_name.k (issue 19 part 1): a valid
LS-DYNA keyword deck (BASE, case 000_good, which must pass) and copies of it with one thing
wrong. Each case states in its comments what it tests and the messages (extended regular
expressions) the output must match, as comments at the end (the line numbers stay BASE's):
    $ expect: REGEX     (one or more)
    $ exit: N           (optional, default 1)
tests/corpus/run_case.py runs a case (`shrike CASE.k --check`) at 1 and 2 ranks. Re-run this
script after editing a case here.
"""
import os

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "inputs", "decks")

BASE = """*KEYWORD
*TITLE
corpus base: an SPH pair above a hex8 plate
*MAT_ELASTIC
         1    2.7e-6      70.0       0.3
*SECTION_SPH
         1       1.2
*SECTION_SOLID
         2         1
*PART
ball
         1         1         1
*PART
plate
         2         2         1
*NODE
       1             0.0             0.0             0.0
       2             4.0             0.0             0.0
       3             4.0             4.0             0.0
       4             0.0             4.0             0.0
       5             0.0             0.0             1.0
       6             4.0             0.0             1.0
       7             4.0             4.0             1.0
       8             0.0             4.0             1.0
      21             1.5             2.0             3.0
      22             2.5             2.0             3.0
*ELEMENT_SOLID
      10       2       1       2       3       4       5       6       7       8
*ELEMENT_SPH
      21       1          2.7e-6
      22       1          2.7e-6
*INITIAL_VELOCITY_GENERATION
         1         2       0.0       0.0       0.0     -10.0
       0.0       0.0       0.0       0.0       0.0       0.0
*CONTROL_TERMINATION
      0.01
*DATABASE_BINARY_D3PLOT
     0.001
*END
"""

CASES = []


def case(name, what, text, *expect, exit=1):
    CASES.append((name, what, text, list(expect), exit))


def tweak(old, new, text=BASE):
    assert old in text, old
    return text.replace(old, new, 1)


def insert(before, lines, text=BASE):
    return tweak(before, lines + before, text)


F = r"[0-9]+_[a-z0-9_]+\.k"  # the case's file name
MAT = "         1    2.7e-6      70.0       0.3\n"
PART1 = "         1         1         1\n"
NODE1 = "       1             0.0             0.0             0.0\n"
SOLID = "      10       2       1       2       3       4       5       6       7       8\n"
SPH1 = "      21       1          2.7e-6\n"
VG1 = "         1         2       0.0       0.0       0.0     -10.0\n"
VG2 = "       0.0       0.0       0.0       0.0       0.0       0.0\n"

case("good", "the valid base deck", BASE, r"input and mesh are valid: 2 part\(s\), 2 particle\(s\)", exit=0)
# --- keywords
case("unknown_keyword", "a keyword the importer does not know", insert("*CONTROL_TERMINATION", "*DEFINE_TABLE\n         1\n"),
     F + r":[0-9]+: \*DEFINE_TABLE: not understood")
case("misspelled_keyword", "a misspelled keyword", tweak("*MAT_ELASTIC\n", "*MAT_ELASTC\n"),
     F + r":4: \*MAT_ELASTC: not understood", r"material 1 is not defined")
case("percent_format", "the I10 (%) format", tweak("*NODE\n", "*NODE %\n"), F + r":16: \*NODE %: the I10 \(%\) format is not supported")
case("text_after_keyword", "text after a keyword name", tweak("*NODE\n", "*NODE extra\n"),
     F + r":16: \*NODE: unexpected text 'extra' after the keyword")
case("lone_star", "a '*' without a name", tweak("*END\n", "*\n"), F + r":[0-9]+: a '\*' without a keyword name")
case("keyword_option", "an unknown *KEYWORD option", tweak("*KEYWORD\n", "*KEYWORD long=maybe\n"),
     F + r":1: \*KEYWORD: option 'long=maybe' is not supported: valid are long=y, long=s")
case("data_before_keyword", "a data line before the first keyword", "       1       2\n" + BASE,
     F + r":1: a data line before the first keyword")
case("binary", "a NUL byte in the deck", tweak("*END\n", "*NODE\n\0\0\0\n"), F + r":[0-9]+: a NUL byte: this is not a text keyword deck")
case("empty_deck", "a deck with no keywords", "$ nothing\n", r"no \*CONTROL_TERMINATION: its ENDTIM is the end time")
case("title_missing", "a _TITLE variant without its title card", tweak("*MAT_ELASTIC\n" + MAT, "*MAT_ELASTIC_TITLE\n*SECTION_SPH\n"),
     r"\*MAT_ELASTIC_TITLE: the _TITLE variant needs its title card")
# --- materials
case("mat_ro_text", "a density that is not a number", tweak(MAT, "         1       abc      70.0       0.3\n"),
     F + r":5: \*MAT_ELASTIC, card 1, field 'RO' \(columns 11-20\): 'abc' is not a number")
case("mat_e_text", "a Young's modulus that is not a number", tweak(MAT, "         1    2.7e-6   seventy       0.3\n"),
     F + r":5: \*MAT_ELASTIC, card 1, field 'E' \(columns 21-30\): 'seventy' is not a number")
case("mat_mid_real", "a material id 1.5", tweak(MAT, "       1.5    2.7e-6      70.0       0.3\n"),
     F + r":5: \*MAT_ELASTIC, card 1, field 'MID' \(columns 1-10\): '1.5' is not an integer")
case("mat_mid_negative", "a negative material id", tweak(MAT, "        -1    2.7e-6      70.0       0.3\n"),
     r"field 'MID' \(columns 1-10\): a material id must be a positive integer")
case("mat_ro_zero", "a zero density", tweak(MAT, "         1       0.0      70.0       0.3\n"), r"field 'RO' \(columns 11-20\): the density RO must be positive")
case("mat_twice", "a material id defined twice", insert("*SECTION_SPH", "*MAT_ELASTIC\n" + MAT), r"material 1 is defined twice")
case("mat_da", "the beam damping DA", tweak(MAT, "         1    2.7e-6      70.0       0.3       0.1\n"),
     r"field 'DA' \(columns 41-50\): given, but Shrike has no counterpart")
case("mat_k", "the bulk modulus K", tweak(MAT, "         1    2.7e-6      70.0       0.3                          50.0\n"),
     r"field 'K' \(columns 61-70\): given, but Shrike has no counterpart \(the bulk modulus follows from E and PR\)")
case("mat_e_overflow", "a Young's modulus of 1e999", tweak(MAT, "         1    2.7e-6    1e+999       0.3\n"),
     r"field 'E' \(columns 21-30\): '1e\+999' is not a number")
case("mat_beta", "kinematic hardening (BETA 0)", tweak("*MAT_ELASTIC\n" + MAT, "*MAT_PLASTIC_KINEMATIC\n         1    2.7e-6      70.0       0.3       0.3       0.5       0.0\n"),
     r"field 'BETA' \(columns 61-70\): BETA = 0.000000: Shrike's J2 plasticity hardens isotropically")
case("mat_src", "Cowper-Symonds rate scaling", tweak("*MAT_ELASTIC\n" + MAT, "*MAT_PLASTIC_KINEMATIC\n         1    2.7e-6      70.0       0.3       0.3       0.5       1.0\n      40.0       5.0\n"),
     r"field 'SRC' \(columns 1-10\): given, but Shrike has no counterpart \(Cowper-Symonds")
# --- sections and parts
case("section_elform", "a fully integrated solid (ELFORM 2)", tweak("         2         1\n", "         2         2\n"),
     r"\*SECTION_SOLID, card 1, field 'ELFORM' \(columns 11-20\): ELFORM = 2 is not supported")
case("section_twice", "a section id defined twice", insert("*SECTION_SOLID", "*SECTION_SPH\n         1       1.3\n"),
     r"\*SECTION_SPH, card 1, field 'SECID' \(columns 1-10\): section 1 is defined twice")
case("section_sphini", "an SPH section with SPHINI", tweak("         1       1.2\n", "         1       1.2       0.2       2.0       0.5\n"),
     r"field 'SPHINI' \(columns 41-50\): given, but Shrike has no counterpart")
case("section_sphkern", "an SPH section with another kernel", tweak("         1       1.2\n", "         1       1.2" + " " * 50 + "         1\n"),
     r"field 'SPHKERN' \(columns 71-80\): given, but Shrike has no counterpart")
case("part_one_card", "a *PART with its heading only", tweak("*PART\nplate\n         2         2         1\n", "*PART\nplate\n"),
     r"\*PART: 1 card\(s\): each part has two")
case("part_no_section", "a part naming a section that does not exist", tweak(PART1, "         1         7         1\n"),
     r"\*PART, card 2, field 'PID' \(columns 1-10\): section 7 is not defined")
case("part_no_material", "a part naming a material that does not exist", tweak(PART1, "         1         1         9\n"),
     r"field 'PID' \(columns 1-10\): material 9 is not defined")
case("part_twice", "a part id defined twice", tweak("         2         2         1\n", "         1         2         1\n"), r"part 1 is defined twice")
case("part_eos", "an EOS id that is not defined", tweak(PART1, "         1         1         1         4\n"),
     r"\*PART, card 2, field 'PID' \(columns 1-10\): EOS 4 is not defined \(\*EOS_...\)")
case("part_hgid", "an hourglass id that is not defined", tweak(PART1, "         1         1         1         0         2\n"),
     r"field 'PID' \(columns 1-10\): hourglass 2 is not defined \(\*HOURGLASS\)")
case("part_grav", "gravity initialisation", tweak(PART1, "         1         1         1         0         0         1\n"), r"field 'GRAV' \(columns 51-60\)")
case("part_tmid", "a thermal material", tweak(PART1, "         1         1         1         0         0         0         0         3\n"),
     r"field 'TMID' \(columns 71-80\)")
case("part_pid_text", "a part id that is not a number", tweak(PART1, "       one         1         1\n"),
     r"field 'PID' \(columns 1-10\): 'one' is not an integer")
case("part_section_kind", "hex8 elements in a part with an SPH section", tweak("         2         2         1\n", "         2         1         1\n"),
     r"part 2 has HEX8 elements but section 1 is a \*SECTION_SPH")
# --- nodes
case("node_x_text", "a coordinate that is not a number", tweak(NODE1, "       1             abc             0.0             0.0\n"),
     F + r":17: \*NODE, card 1, field 'X' \(columns 9-24\): 'abc' is not a number")
case("node_twice", "a node id defined twice", tweak("      21             1.5", "       1             1.5"), r"node 1 is defined twice")
case("node_zero", "node id 0", tweak(NODE1, "       0             0.0             0.0             0.0\n"), r"field 'NID' \(columns 1-8\): a node id must be a positive integer")
case("node_tc", "a node with translational constraints", tweak(NODE1, "       1             0.0             0.0             0.0       7\n"),
     r"field 'TC' \(columns 57-64\): given, but Shrike has no counterpart \(translational constraints: use a Velocity condition\)")
case("node_wide", "text beyond the node card's columns", tweak(NODE1, "       1             0.0             0.0             0.0       0       0       junk\n"),
     r"\*NODE, card 1: text 'junk' beyond column 72")
case("node_tab", "a tab in a node card", tweak(NODE1, "1\t0.0\t0.0\t0.0\n"), r"\*NODE, card 1: a tab character")
case("node_commas", "a free-format node card with too many fields", tweak(NODE1, "1,0,0,0,0,0,0\n"),
     r"\*NODE, card 1: 7 comma-separated fields, the card has 6")
case("node_free_format_bad", "a free-format coordinate that is not a number", tweak(NODE1, "1,0.0,zero,0.0\n"),
     r"\*NODE, card 1, field 'Y' \(item 3\): 'zero' is not a number")
# --- elements
case("solid_unknown_node", "a hex8 on a node that does not exist", tweak(SOLID, "      10       2       1       2       3       4       5       6       7      99\n"),
     r"\*ELEMENT_SOLID, card 1, field 'PID' \(columns 9-16\): node 99 is not defined \(\*NODE\)")
case("solid_unknown_part", "a hex8 of a part that does not exist", tweak(SOLID, "      10       5       1       2       3       4       5       6       7       8\n"),
     r"field 'PID' \(columns 9-16\): part 5 is not defined \(\*PART\)")
case("solid_short", "a hex8 with 7 nodes", tweak(SOLID, "      10       2       1       2       3       4       5       6       7\n"),
     r"field 'N8' \(columns 73-80\): a node id must be a positive integer \(the element needs 8 nodes\)")
case("solid_eid_zero", "element id 0", tweak(SOLID, "       0       2       1       2       3       4       5       6       7       8\n"),
     r"field 'EID' \(columns 1-8\): an element id must be a positive integer")
case("solid_inverted", "a hex8 with its faces swapped (negative volume)", tweak(SOLID, "      10       2       5       6       7       8       1       2       3       4\n"),
     r"Shrike/Parts/plate: ", r"(inverted|negative|volume)")
case("sph_mass_zero", "a particle of mass 0", tweak(SPH1, "      21       1             0.0\n"), r"\*ELEMENT_SPH, card 1, field 'MASS' \(columns 17-32\): a particle's mass must be positive")
case("sph_mass_negative", "a particle of negative mass", tweak(SPH1, "      21       1         -2.7e-6\n"), r"field 'MASS' \(columns 17-32\): a particle's mass must be positive")
case("sph_unknown_part", "a particle of a part that does not exist", tweak(SPH1, "      21       8          2.7e-6\n"), r"field 'PID' \(columns 9-16\): part 8 is not defined")
case("sph_unknown_node", "a particle on a node that does not exist", tweak(SPH1, "      31       1          2.7e-6\n"), r"node 31 is not defined \(\*NODE\)")
case("mixed_part", "a particle in the hex8 part", tweak("      22       1          2.7e-6\n", "      22       2          2.7e-6\n"),
     r"part 2 mixes element types: a Shrike part holds one kind")
case("shell_triangle", "a triangular shell (N3 = N4)", insert("*ELEMENT_SPH", "*ELEMENT_SHELL\n      30       2       1       2       3       3\n"),
     r"\*ELEMENT_SHELL, card 1, field 'N4' \(columns 41-48\): a triangle \(N3 = N4\) is not supported")
# --- initial velocity, controls, output
case("velocity_styp", "an initial velocity by node set (STYP 3)", tweak(VG1, "         1         3       0.0       0.0       0.0     -10.0\n"),
     r"field 'STYP' \(columns 11-20\): STYP = 3 is not supported yet: STYP = 1 \(ID is a \*SET_PART\) or 2")
case("velocity_unknown_part", "an initial velocity of a part that does not exist", tweak(VG1, "         9         2       0.0       0.0       0.0     -10.0\n"),
     r"\*INITIAL_VELOCITY_GENERATION, card 1, field 'ID' \(columns 1-10\): part 9 is not defined")
case("velocity_axis", "a rotation without an axis", tweak(VG1, "         1         2       5.0       0.0       0.0     -10.0\n"),
     r"field 'NX' \(columns 31-40\): OMEGA is given but the axis NX, NY, NZ is zero")
case("velocity_one_card", "an initial velocity without its second card", tweak(VG2, ""),
     r"\*INITIAL_VELOCITY_GENERATION: card 2 is missing")
case("velocity_irigid", "IRIGID given", tweak(VG2, "       0.0       0.0       0.0       0.0       0.0       0.0                   1\n"),
     r"field 'IRIGID' \(columns 71-80\): given")
case("termination_missing", "no *CONTROL_TERMINATION", tweak("*CONTROL_TERMINATION\n      0.01\n", ""), r"no \*CONTROL_TERMINATION")
case("termination_zero", "an end time of 0", tweak("      0.01\n", "       0.0\n"), r"field 'ENDTIM' \(columns 1-10\): the end time must be positive")
case("termination_text", "an end time that is not a number", tweak("      0.01\n", "      soon\n"), r"field 'ENDTIM' \(columns 1-10\): 'soon' is not a number")
case("termination_endcyc", "a cycle limit", tweak("      0.01\n", "      0.01      1000\n"), r"field 'ENDCYC' \(columns 11-20\): given, but Shrike has no counterpart \(a step limit\)")
case("d3plot_negative", "a negative plot interval", tweak("     0.001\n", "    -0.001\n"), r"field 'DT' \(columns 1-10\): the output interval must not be negative")
case("d3plot_lcdt", "a plot interval curve", tweak("     0.001\n", "     0.001         5\n"), r"field 'LCDT' \(columns 11-20\): given")
# --- *PARAMETER and *INCLUDE
case("param_undefined", "a reference to an undefined parameter", tweak(MAT, "         1      &rho      70.0       0.3\n"),
     r"field 'RO' \(columns 11-20\): '&rho' names no \*PARAMETER")
case("param_suggest", "a misspelled parameter reference", insert("*MAT_ELASTIC", "*PARAMETER\nR rho     2.7e-6\n", tweak(MAT, "         1      &rh0      70.0       0.3\n")),
     r"'&rh0' names no \*PARAMETER\. Did you mean '&RHO'\?")
case("param_type", "a parameter of type X", insert("*MAT_ELASTIC", "*PARAMETER\nX rho     2.7e-6\n"), r"\*PARAMETER: 'X rho' is not a parameter")
case("param_twice", "a parameter defined twice", insert("*MAT_ELASTIC", "*PARAMETER\nR a       1.0       R a       2.0\n"), r"\*PARAMETER: parameter 'A' is defined twice")
case("param_integer", "an integer parameter 1.5", insert("*MAT_ELASTIC", "*PARAMETER\nI n       1.5\n"), r"\*PARAMETER: parameter 'N' = '1.5' is not an integer")
case("param_expression", "*PARAMETER_EXPRESSION", insert("*MAT_ELASTIC", "*PARAMETER_EXPRESSION\nR a       2*3\n"),
     r"\*PARAMETER_EXPRESSION is not supported")
case("include_missing", "an *INCLUDE of a file that does not exist", insert("*END", "*INCLUDE\nno_such_file.k\n"),
     F + r":[0-9]+: \*INCLUDE: cannot open '.*no_such_file.k': No such file or directory")
case("include_self", "a deck that includes itself", None, r"\*INCLUDE: circular inclusion: ")
case("include_directory", "an *INCLUDE of a directory", insert("*END", "*INCLUDE\n.\n"), r"\*INCLUDE: '.*' is a directory")
case("include_path", "*INCLUDE_PATH", insert("*END", "*INCLUDE_PATH\n/tmp\n"), r"\*INCLUDE_PATH is not supported: use \*INCLUDE")

# --- sets, constraints, rigid bodies, history (added with them)
NSET = "*SET_NODE_LIST\n         3\n         1         2\n"
case("spc_unknown_set", "a constraint on a node set that does not exist", insert("*CONTROL_TERMINATION", "*BOUNDARY_SPC_SET\n         3         0         1         1         1\n"),
     r"\*BOUNDARY_SPC_SET, card 1, field 'NSID' \(columns 1-10\): node set 3 is not defined \(\*SET_NODE_LIST\)")
case("spc_flag", "a constraint flag 2", insert("*CONTROL_TERMINATION", NSET + "*BOUNDARY_SPC_SET\n         3         0         2\n"),
     r"field 'DOFX' \(columns 21-30\): a constraint flag is 0 \(free\) or 1 \(fixed\)")
case("spc_cid", "a constraint in a local system", insert("*CONTROL_TERMINATION", NSET + "*BOUNDARY_SPC_SET\n         3         4         1\n"),
     r"field 'CID' \(columns 11-20\): given, but Shrike has no counterpart \(local coordinate systems\)")
case("set_unknown_node", "a node set with a node that does not exist", insert("*CONTROL_TERMINATION", "*SET_NODE_LIST\n         3\n         1        77\n"),
     r"\*SET_NODE_LIST, card 1, field 'SID' \(columns 1-10\): node 77 of the set is not defined \(\*NODE\)")
case("set_twice", "a node set id defined twice", insert("*CONTROL_TERMINATION", NSET + NSET), r"node set 3 is defined twice")
case("set_attribute", "a node set with attributes", insert("*CONTROL_TERMINATION", "*SET_NODE_LIST\n         3       1.0\n         1\n"),
     r"field 'DA1' \(columns 11-20\): given, but Shrike has no counterpart \(set attributes\)")
case("part_set_unknown_part", "a part set with a part that does not exist", insert("*CONTROL_TERMINATION", "*SET_PART_LIST\n         4\n         1         9\n"),
     r"\*SET_PART_LIST, card 1, field 'SID' \(columns 1-10\): part 9 of part set 4 is not defined \(\*PART\)")
case("velocity_part_set_missing", "an initial velocity by a part set that does not exist", tweak(VG1, "         6         1       0.0       0.0       0.0     -10.0\n"),
     r"field 'ID' \(columns 1-10\): part set 6 is not defined \(\*SET_PART_LIST\)")
case("rigid_partial", "a free rigid body held in x only (valid)", tweak("         2         2         1\n", "         2         2         5\n",
     tweak("*MAT_ELASTIC\n" + MAT, "*MAT_ELASTIC\n" + MAT + "*MAT_RIGID\n         5   7.85e-6\n       1.0         1         0\n")),
     r"input and mesh are valid", exit=0)
case("rigid_card3", "a rigid body with local constraints (card 3)", tweak("*MAT_ELASTIC\n" + MAT, "*MAT_ELASTIC\n" + MAT + "*MAT_RIGID\n         5   7.85e-6\n         0\n         1\n"),
     r"\*MAT_RIGID: card 3 \(local constraints or alias\) is not supported")
case("rigid_coupling", "a rigid body coupled to another code", tweak("*MAT_ELASTIC\n" + MAT, "*MAT_ELASTIC\n" + MAT + "*MAT_RIGID\n         5   7.85e-6                          1.0\n"),
     r"field 'N' \(columns 41-50\): given, but Shrike has no counterpart \(coupling with other codes\)")
case("glstat_negative", "a negative history interval", insert("*END", "*DATABASE_GLSTAT\n   -1.0e-4\n"),
     r"\*DATABASE_GLSTAT, card 1, field 'DT' \(columns 1-10\): the output interval must not be negative")

# --- materials and equations of state (the second subset)
NULLMAT = "*MAT_NULL\n         3    1.0e-6\n"
GRUN = "*EOS_GRUNEISEN\n         4    1500.0      2.56    -1.986    0.2268       0.5\n"
def fluid_ball(extra="", part="         1         1         3         4\n"):
    return tweak(PART1, part, insert("*SECTION_SPH", NULLMAT + GRUN + extra))
case("null_no_eos", "a *MAT_NULL part without an EOS", fluid_ball(part="         1         1         3\n"),
     r"\*PART, card 2, field 'PID' \(columns 1-10\): part 1's material 3 .* takes its pressure from an equation of state: give the part's EOSID")
case("null_positive_pc", "a positive pressure cutoff", tweak(NULLMAT, "*MAT_NULL\n         3    1.0e-6       0.1\n", fluid_ball()),
     r"\*MAT_NULL, card 1, field 'PC' \(columns 21-30\): the pressure cutoff PC must be zero or negative")
case("null_viscosity", "a fluid viscosity (no counterpart)", tweak(NULLMAT, "*MAT_NULL\n         3    1.0e-6       0.0      1e-6\n", fluid_ball()),
     r"field 'MU' \(columns 31-40\): given, but Shrike has no counterpart \(a fluid's physical viscosity\)")
case("eos_twice", "an EOS id defined twice", fluid_ball(GRUN), r"\*EOS_GRUNEISEN, card 1, field 'EOSID' \(columns 1-10\): EOS 4 is defined twice")
case("eos_no_c", "a Gruneisen EOS without its sound speed", tweak(GRUN, "*EOS_GRUNEISEN\n         4\n", fluid_ball()),
     r"field 'C' \(columns 11-20\): the sound speed C must be positive")
case("eos_v0", "an initial relative volume other than 1", tweak(GRUN, GRUN + "       0.9\n", fluid_ball()),
     r"field 'V0' \(columns 1-10\): an initial relative volume V0 other than 1 is not supported")
case("eos_on_rigid", "an EOS on a rigid part", tweak("         2         2         1\n", "         2         2         5         4\n",
     insert("*SECTION_SPH", "*MAT_RIGID\n         5   7.85e-6\n" + GRUN)), r"part 2 is rigid: an EOSID has no meaning for it")
case("linpoly_no_c1", "a linear polynomial EOS without C1", tweak(GRUN, "*EOS_LINEAR_POLYNOMIAL\n         4       0.0\n", fluid_ball()),
     r"\*EOS_LINEAR_POLYNOMIAL, card 1, field 'C1' \(columns 21-30\): C1 \(the bulk modulus\) must be positive")
def row(*fields):
    return "".join("%10s" % f for f in fields).rstrip() + "\n"
JC = ("*MAT_JOHNSON_COOK\n" + row(6, "4.43e-6", 41.9, 110.0, 0.34) +
      row(1.098, 1.092, 0.93, 0.014, 1.1, 1878.0, 293.0, 0.001) + row(560.0, "", 1.0))
def jc(text):
    return tweak("         2         2         1\n", "         2         2         6\n", insert("*SECTION_SPH", text))
case("jc_good", "a Johnson-Cook hex8 plate (valid)", jc(JC), r"input and mesh are valid: 2 part\(s\), 2 particle\(s\)", exit=0)
case("jc_no_a", "a Johnson-Cook material without A", jc(JC.replace("     1.098", "       0.0")),
     r"\*MAT_JOHNSON_COOK, card 2, field 'A' \(columns 1-10\): the yield stress A must be positive")
case("jc_spall", "a spall model Shrike lacks", jc(JC.replace(row(560.0, "", 1.0), row(560.0, -2.0, 2.0))),
     r"field 'SPALL' \(columns 21-30\): SPALL = 2 with PC = -2 is not supported: Shrike has no spall model; SPALL = 1")
case("jc_rate_no_epso", "a strain-rate term without its reference rate", jc(JC.replace("     0.001\n", "\n")),
     r"field 'EPSO' \(columns 71-80\): the reference strain rate EPSO must be positive when C is given")
case("jc_no_cp", "thermal softening without a specific heat", jc(JC.replace(row(560.0, "", 1.0), row(0.0, "", 1.0))),
     r"field 'CP' \(columns 1-10\): the specific heat CP must be positive when TM is given")
case("jc_no_e_no_eos", "no E and no EOS", jc(JC.replace(row(6, "4.43e-6", 41.9, 110.0, 0.34), row(6, "4.43e-6", 41.9))),
     r"\*MAT_JOHNSON_COOK, card 1, field 'MID' \(columns 1-10\): E is blank and the part has no EOS")
case("jc_rateop", "another strain-rate form", jc(JC.replace(row(6, "4.43e-6", 41.9, 110.0, 0.34), row(6, "4.43e-6", 41.9, 110.0, 0.34, "", "", 1))),
     r"field 'RATEOP' \(columns 71-80\): given, but Shrike has no counterpart")
case("plp_curve", "a piecewise-linear hardening curve (not supported yet)",
     jc("*MAT_PIECEWISE_LINEAR_PLASTICITY\n" + row(6, "7.85e-6", 210.0, 0.3, 0.25, 1.0) + row(0.0, 0.0, 7)),
     r"\*MAT_PIECEWISE_LINEAR_PLASTICITY, card 2, field 'LCSS' \(columns 21-30\): curve 7 is not defined \(\*DEFINE_CURVE\)")
case("plp_good", "a bilinear *MAT_024 (valid)", jc("*MAT_024\n" + row(6, "7.85e-6", 210.0, 0.3, 0.25, 1.0)),
     r"input and mesh are valid", exit=0)
# --- curves
case("curve_decreasing", "a curve whose abscissas do not increase", insert("*END", "*DEFINE_CURVE\n         1\n                 0.0                 0.0\n                 1.0                 2.0\n                 0.5                 2.0\n"),
     r"\*DEFINE_CURVE, card 4, field 'A' \(columns 1-20\): the abscissas must increase \(0.5 after 1\)")
case("curve_one_point", "a curve of one point", insert("*END", "*DEFINE_CURVE\n         1\n                 0.0                 0.0\n"),
     r"\*DEFINE_CURVE, card 1, field 'LCID' \(columns 1-10\): a curve needs at least two points")
# --- controls
case("tssfac_large", "a time-step factor above 0.9", insert("*END", "*CONTROL_TIMESTEP\n       0.0      0.95\n"),
     r"\*CONTROL_TIMESTEP, card 1, field 'TSSFAC' \(columns 11-20\): TSSFAC must lie in \(0, 0.9\]")
case("mass_scaling", "mass scaling", insert("*END", "*CONTROL_TIMESTEP\n       0.0       0.9         0       0.0   -1.0e-6\n"),
     r"field 'DT2MS' \(columns 41-50\): given, but Shrike has no counterpart \(mass scaling\)")
case("sph_form", "an SPH formulation Shrike lacks", insert("*END", "*CONTROL_SPH\n         1         0    1.0e20         3       150         5\n"),
     r"\*CONTROL_SPH, card 1, field 'FORM' \(columns 51-60\): FORM = 5 is not supported")
case("sph_2d", "a 2-D SPH model", insert("*END", "*CONTROL_SPH\n         1         0    1.0e20         2\n"),
     r"field 'IDIM' \(columns 31-40\): IDIM = 2: Shrike's SPH is 3-D")
case("hourglass_ihq", "an hourglass form Shrike lacks", insert("*END", "*CONTROL_HOURGLASS\n         6       0.1\n"),
     r"\*CONTROL_HOURGLASS, card 1, field 'IHQ' \(columns 1-10\): IHQ = 6 is not supported")
case("hourglass_twice", "an hourglass id defined twice", insert("*END", "*HOURGLASS\n         1         1\n         1         4      0.05\n"),
     r"\*HOURGLASS, card 2, field 'HGID' \(columns 1-10\): hourglass 1 is defined twice")
case("viscosity_mixed", "SPH parts with different viscosities",
     tweak("*PART\nplate\n         2         2         1\n", "*PART\nplate\n         2         2         1\n*PART\nball2\n         3         1         1         0         1\n",
           insert("*END", "*HOURGLASS\n         1         1       0.1                 1.0       1.0\n").replace("      22       1          2.7e-6\n", "      22       3          2.7e-6\n")),
     r"part 3's bulk viscosity Q1 = 1, Q2 = 1 differs from that of .*: Shrike has one SPH artificial viscosity")
case("bulk_negative", "a negative bulk viscosity", insert("*END", "*CONTROL_BULK_VISCOSITY\n      -1.0\n"),
     r"\*CONTROL_BULK_VISCOSITY, card 1, field 'Q1' \(columns 1-10\): Q1 must not be negative")
# --- contacts
CONTACT = "*CONTACT_AUTOMATIC_NODES_TO_SURFACE\n         1         2         3         3\n       0.0       0.0       0.0       0.0      20.0\n       1.0       1.0\n         1\n"
case("contact_good", "an SPH-to-plate contact (valid)", insert("*END", CONTACT), r"input and mesh are valid", exit=0)
case("contact_sstyp", "a slave type Shrike lacks", insert("*END", CONTACT.replace("         3         3\n", "         5         3\n", 1)),
     r"\*CONTACT_AUTOMATIC_NODES_TO_SURFACE, card 1, field 'SSTYP' \(columns 21-30\): SSTYP = 5 is not supported")
case("contact_segments", "a segment-set master that is not defined", insert("*END", CONTACT.replace("         3         3\n", "         3         0\n", 1)),
     r"field 'SSID' \(columns 1-10\): master segment set 2 is not defined \(\*SET_SEGMENT\)")
case("contact_no_part", "a contact naming a part that does not exist", insert("*END", CONTACT.replace("         1         2         3", "         1         9         3", 1)),
     r"\*CONTACT_AUTOMATIC_NODES_TO_SURFACE, card 1, field 'SSID' \(columns 1-10\): master part 9 is not defined \(\*PART\)")
case("contact_sph_master", "an SPH part as the master", insert("*END", CONTACT.replace("         1         2         3", "         2         1         3", 1)),
     r"master part 1 is SPH: the masters are FE parts' faces")
case("contact_vdc", "a damping above 100 % of critical", insert("*END", CONTACT.replace("      20.0\n", "     120.0\n")),
     r"field 'VDC' \(columns 41-50\): VDC is a percentage of critical damping: 0 to 100")
case("contact_soft2", "the segment-based contact (SOFT = 2)", insert("*END", CONTACT.replace("\n         1\n", "\n         2\n")),
     r"field 'SOFT' \(columns 1-10\): SOFT = 2 is not supported")
case("contact_short", "a contact without its third card", insert("*END", "*CONTACT_AUTOMATIC_NODES_TO_SURFACE\n         1         2         3         3\n       0.0\n"),
     r"\*CONTACT_AUTOMATIC_NODES_TO_SURFACE: 2 card\(s\): a contact needs three")
case("contact_sfm", "a master stiffness factor", insert("*END", CONTACT.replace("       1.0       1.0\n", "       1.0       2.0\n")),
     r"field 'SFM' \(columns 11-20\): given, but Shrike has no counterpart")
case("contact_thickness", "a contact thickness", insert("*END", CONTACT.replace("       1.0       1.0\n", "       1.0       1.0       0.5\n")),
     r"field 'SST' \(columns 21-30\): given, but Shrike has no counterpart \(contact thicknesses")

# --- prescribed rigid motion
RIGIDPLATE = lambda con: tweak("         2         2         1\n", "         2         2         5\n",
                               insert("*SECTION_SPH", "*MAT_RIGID\n         5   7.85e-6\n" + con))
CURVE = "*DEFINE_CURVE\n         4\n                 0.0                 1.0\n                 1.0                 1.0\n"
def spin(card, con="       1.0         7         5\n", curve=CURVE):
    return insert("*END", "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n" + card + curve, RIGIDPLATE(con))
case("spin_good", "a rigid plate turning about x (valid)", spin("         2         5         0         4\n"),
     r"input and mesh are valid", exit=0)
case("spin_dof8", "a rotation about a vector", spin("         2         8         0         4\n"),
     r"\*BOUNDARY_PRESCRIBED_MOTION_RIGID, card 1, field 'DOF' \(columns 11-20\): DOF = 8 is not supported")
case("spin_vad", "a prescribed displacement", spin("         2         5         2         4\n"),
     r"field 'VAD' \(columns 21-30\): VAD = 2 is not supported: 0 \(the curve is a velocity\)")
case("spin_no_curve", "a motion naming a curve that does not exist", spin("         2         5         0         9\n"),
     r"field 'PID' \(columns 1-10\): curve 9 is not defined \(\*DEFINE_CURVE\)")
case("spin_elastic", "a prescribed motion on a deformable part", insert("*END", "*BOUNDARY_PRESCRIBED_MOTION_RIGID\n         2         5         0         4\n" + CURVE),
     r"part 2 is not rigid \(\*MAT_RIGID\): Shrike prescribes the motion of rigid parts only")
case("spin_constrained", "a prescribed rotation the material also constrains", spin("         2         5         0         4\n", con="       1.0         7         7\n"),
     r"DOF 5 of part 2 is also constrained by its \*MAT_RIGID")
case("spin_death", "a motion with a death time", spin("         2         5         0         4       1.0         0       0.5\n"),
     r"field 'DEATH' \(columns 61-70\): a death time is not supported")
case("rigid_con_code", "a constraint code out of range", RIGIDPLATE("       1.0         8         0\n"),
     r"\*MAT_RIGID, card 2, field 'CON1' \(columns 11-20\): CON1 = 8 is not a global constraint code \(0 to 7\)")

SEG = "*SET_SEGMENT\n         7\n         5         6         7         8\n"
case("segment_good", "an SPH-to-face contact on a segment set (valid)",
     insert("*END", SEG + CONTACT.replace("         1         2         3         3\n", "         1         7         3         0\n", 1)),
     r"input and mesh are valid", exit=0)
case("segment_not_face", "a segment that is no element's face",
     insert("*END", "*SET_SEGMENT\n         7\n         1         2         7         8\n" + CONTACT.replace("         1         2         3         3\n", "         1         7         3         0\n", 1)),
     r"\*SET_SEGMENT, card 1, field 'SID' \(columns 1-10\): segment 1 \(nodes 1 2 7 8\) is not the face of a solid or shell element")
case("segment_triangle", "a triangular segment", insert("*END", "*SET_SEGMENT\n         7\n         5         6         7         7\n"),
     r"\*SET_SEGMENT, card 2, field 'N4' \(columns 31-40\): a triangular segment \(N3 = N4\) is not supported")

PLPC = "*MAT_PIECEWISE_LINEAR_PLASTICITY\n" + row(6, "7.85e-6", 210.0, 0.3) + row(0.0, 0.0, 7)
def plp_curve(points):
    return jc(PLPC + "*DEFINE_CURVE\n         7\n" + "".join("%20s%20s\n" % p for p in points))
case("plp_curve_good", "a *MAT_024 with its hardening curve (valid)", plp_curve([("0.0", "0.25"), ("0.1", "0.35"), ("1.0", "0.5")]),
     r"input and mesh are valid", exit=0)
case("plp_curve_soft", "a softening hardening curve", plp_curve([("0.0", "0.25"), ("0.1", "0.35"), ("1.0", "0.3")]),
     r"field 'LCSS' \(columns 21-30\): the hardening curve cannot be used: its yield stress falls at point 3 \(softening is not supported\)")
case("plp_curve_start", "a hardening curve not starting at 0", plp_curve([("0.05", "0.25"), ("1.0", "0.5")]),
     r"the hardening curve cannot be used: its first plastic strain is 0.05, not 0")
case("plp_both", "both a curve and EPS/ES points", jc(PLPC + row(0.0, 0.1) + row(0.25, 0.35) + "*DEFINE_CURVE\n         7\n" + "%20s%20s\n%20s%20s\n" % ("0.0", "0.25", "1.0", "0.5")),
     r"field 'ES1' \(columns 1-10\): both LCSS and the EPS/ES points are given")

# --- element sets as contact surfaces (STYP 1)
ESET = lambda sets: insert("*END", sets + CONTACT.replace("         1         2         3         3\n", "         1         7         3         1\n", 1))
case("solid_set_good", "an SPH-to-face contact on a solid set (valid)", ESET("*SET_SOLID\n         7\n        10\n"),
     r"input and mesh are valid", exit=0)
case("solid_set_element", "a solid set naming an element that does not exist", ESET("*SET_SOLID\n         7\n        10        11\n"),
     r"\*SET_SOLID, card 1, field 'SID' \(columns 1-10\): solid 11 is not an element of the deck \(\*ELEMENT_SOLID\)")
case("shell_set_missing", "a contact on a shell set that does not exist", ESET(""),
     r"field 'SSID' \(columns 1-10\): master shell set 7 is not defined \(\*SET_SHELL_LIST, or \*SET_SOLID\)")
case("set_range_reversed", "a generated range that ends before it starts", ESET("*SET_SOLID_GENERATE\n         7\n        10         9\n"),
     r"\*SET_SOLID_GENERATE, card 2, field 'E1' \(columns 11-20\): the range ends at 9, before its first id 10")
case("shell_set_solid", "a shell set naming a solid", ESET("*SET_SHELL_LIST\n         7\n        10\n"),
     r"\*SET_SHELL_LIST, card 1, field 'SID' \(columns 1-10\): shell 10 is not an element of the deck \(\*ELEMENT_SHELL\)")

# --- *EOS_TABULATED
TAB = lambda ev, c: tweak("*PART\nball\n         1         1         1\n", "*PART\nball\n         1         1         2         3\n",
                          insert("*SECTION_SPH", "*MAT_NULL\n         2    1.0e-6\n*EOS_TABULATED\n         3\n" + ev + " " * 80 + "\n" + c))
TABROW = lambda *v: "".join("%16s" % x for x in v) + "\n"
case("eos_tabulated_good", "an SPH fluid with a tabulated EOS (valid)", TAB(TABROW("0.0", "-0.1", "-0.2"), TABROW("0.0", "1.0", "3.0")),
     r"input and mesh are valid", exit=0)
case("eos_tabulated_order", "volumetric strains that rise", TAB(TABROW("0.0", "-0.1", "0.1"), TABROW("0.0", "1.0", "3.0")),
     r"\*EOS_TABULATED, card 2, field 'EV3' \(columns 33-48\): the volumetric strains EV must decrease \(from tension into compression\): EV3 = 0.1 after -0.1")
case("eos_tabulated_falls", "cold pressures that fall with compression", TAB(TABROW("0.0", "-0.1", "-0.2"), TABROW("0.0", "1.0", "0.5")),
     r"'Cold Pressures' must not fall with compression: point 3")
case("eos_tabulated_cards", "an eighth card", TAB(TABROW("0.0", "-0.1"), TABROW("0.0", "1.0") + "\n".join([" " * 80] * 3) + "\n" + TABROW("1.0")),
     r"\*EOS_TABULATED: 8 cards: \*EOS_TABULATED has seven")


def main():
    os.makedirs(OUT, exist_ok=True)
    for f in os.listdir(OUT):
        if f.endswith(".k"):
            os.remove(os.path.join(OUT, f))
    for n, (name, what, text, expect, exit_) in enumerate(CASES):
        fn = f"{n:03d}_{name}.k"
        if text is None:  # include_self: the deck includes its own file
            text = insert("*END", f"*INCLUDE\n{fn}\n")
        # The directives go last, as comments, so that the deck's line numbers are BASE's.
        tail = f"$ Malformed deck ({name}): {what}.\n"
        for e in expect:
            tail += f"$ expect: {e}\n"
        if exit_ != 1:
            tail += f"$ exit: {exit_}\n"
        with open(os.path.join(OUT, fn), "wb") as f:
            f.write((text + tail).encode("latin-1"))
    print(f"{len(CASES)} decks in {os.path.normpath(OUT)}")


if __name__ == "__main__":
    main()
