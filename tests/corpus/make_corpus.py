#!/usr/bin/env python3
"""Writes the bad-input corpus tests/inputs/corpus/NNN_name.xml (issue 8).

Each case is a small input with one thing wrong. Its comments state what it tests, the message
fragments (extended regular expressions) the output must match and, when not 1, the exit code:
    <!-- expect: REGEX -->   (one or more)
    <!-- exit: N -->         (optional, default 1)
    <!-- mode: run -->       (optional: run it instead of --check)
Meshes named meshes/*.e are made at test time by make_meshes.py. Re-run this script after
editing a case here; tests/corpus/run_case.py runs one case.
"""
import os
import sys

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "inputs", "corpus")


def p(name, type_, value):
    return f'<Parameter name="{name}" type="{type_}" value="{value}"/>'


def d(n, v): return p(n, "double", v)
def s(n, v): return p(n, "string", v)
def i(n, v): return p(n, "int", v)
def b(n, v): return p(n, "bool", v)
def a(n, v): return p(n, "Array(double)", v)
def sa(n, v): return p(n, "Array(string)", v)


def L(name, *items):
    body = "\n".join("  " + line for it in items for line in it.split("\n"))
    return f'<ParameterList name="{name}">\n{body}\n</ParameterList>'


def elastic(name="aluminium", density="2.7e-6", E="70", nu="0.3", extra=()):
    return L(name, s("Type", "Elastic"), d("Density", density), d("Young's Modulus", E),
             d("Poisson's Ratio", nu), *extra)


def sph_box(name="block", material="aluminium", extra=(), lo="{0, 0, 0}", hi="{3, 3, 3}",
            spacing="1"):
    return L(name, s("Type", "SPH"), s("Material", material), s("Generate", "Box"),
             a("Lower Corner", lo), a("Upper Corner", hi), d("Spacing", spacing), *extra)


def solid_box(name="plate", material="aluminium", lo="{-2, -2, -2}", hi="{5, 5, -0.5}",
              cells="{2, 2, 1}", extra=()):
    return L(name, s("Type", "Solid"), s("Material", material), s("Generate", "Box"),
             a("Lower Corner", lo), a("Upper Corner", hi), a("Cells", cells), *extra)


def shell_plate(name="skin", material="aluminium", extra=(), thickness="1"):
    return L(name, s("Type", "Shell"), s("Material", material), d("Thickness", thickness),
             s("Generate", "Plate"), a("Origin", "{-2, -2, -3}"), a("Edge U", "{7, 0, 0}"),
             a("Edge V", "{0, 7, 0}"), i("Cells U", "2"), i("Cells V", "2"), *extra)


TIME = L("Time", d("End Time", "0.01"))


def doc(materials=None, parts=None, bcs=None, contacts=None, time=TIME, extra=(), mesh=None):
    items = []
    if mesh is not None:
        items.append(L("Mesh", s("File", mesh)))
    items.append(L("Materials", *(materials if materials is not None else [elastic()])))
    items.append(L("Parts", *(parts if parts is not None else [sph_box()])))
    if bcs:
        items.append(L("Boundary Conditions", *bcs))
    if contacts:
        items.append(L("Contacts", *contacts))
    if time:
        items.append(time)
    items.extend(extra)
    return L("Shrike", *items)


def contact(slaves="{block}", masters="{plate}", extra=()):
    return L("impact", s("Type", "Particles to Surface"), sa("Slave Parts", slaves),
             sa("Master Parts", masters), *extra)


FE = dict(parts=[sph_box(), solid_box()])
CASES = []


def case(name, what, text, *expect, exit=1, mode="check"):
    CASES.append((name, what, text, list(expect), exit, mode))


def tweak(text, old, new):
    assert old in text, old
    return text.replace(old, new, 1)


GOOD = doc()

# --- XML syntax --------------------------------------------------------------------------------
case("xml_truncated_mid_tag", "the file ends inside a tag", GOOD[: GOOD.index("Spacing") + 3],
     r"not a valid Teuchos XML parameter list")
case("xml_truncated_mid_list", "the file ends after a complete parameter, lists unclosed",
     GOOD[: GOOD.index("</ParameterList>")], r"not a valid Teuchos XML parameter list")
case("xml_mismatched_close", "a closing tag of the wrong name", tweak(GOOD, "</ParameterList>", "</Parameter>"),
     r"not a valid Teuchos XML parameter list")
case("xml_garbage", "plain text, not XML", "this is not an input file\n", r"not a valid Teuchos XML parameter list")
case("xml_wrong_root", "a root element that is not a ParameterList", "<Shrike>\n" + TIME + "\n</Shrike>\n",
     r"_xml_wrong_root.xml: not a valid Teuchos XML parameter list: the root element is <Shrike>, expected <ParameterList")
case("xml_missing_type", "a parameter without a type attribute",
     tweak(GOOD, 'type="double" value="0.01"', 'value="0.01"'), r"_xml_missing_type.xml: Shrike/Time: parameter 'End Time' has no 'type' attribute")
case("xml_unknown_type", "a parameter type Teuchos does not know",
     tweak(GOOD, 'name="End Time" type="double"', 'name="End Time" type="float"'), r"_xml_unknown_type.xml: Shrike/Time: parameter 'End Time' has type 'float'", r"valid types are double, int")
case("xml_missing_value", "a parameter without a value attribute",
     tweak(GOOD, 'type="double" value="0.01"', 'type="double"'), r"_xml_missing_value.xml: Shrike/Time: parameter 'End Time' has no 'value' attribute")
case("xml_missing_name", "a parameter without a name attribute",
     tweak(GOOD, 'name="End Time" ', ''), r"_xml_missing_name.xml: Shrike/Time: a <Parameter> without a 'name' attribute")
case("xml_duplicate_parameter", "the same parameter twice in one list",
     tweak(GOOD, d("End Time", "0.01"), d("End Time", "0.01") + d("End Time", "0.02")),
     r"_xml_duplicate_parameter.xml: Shrike/Time: 'End Time' is given twice")
case("xml_unclosed_comment", "a comment that never ends", tweak(GOOD, "<ParameterList name=\"Time\">", "<!-- <ParameterList name=\"Time\">"),
     r"not a valid Teuchos XML parameter list")
case("xml_entity_expansion", "an entity definition (billion laughs)",
     '<?xml version="1.0"?>\n<!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">]>\n'
     + tweak(GOOD, 'value="0.01"', 'value="&lol2;"'), r"_xml_entity_expansion.xml: not a valid Teuchos XML parameter list: XML parse error at line [0-9]+")
case("xml_binary", "binary bytes", None, r"_xml_binary.xml: (not a valid Teuchos XML|the input file)")
case("xml_whitespace_only", "only blanks and newlines", "  \n\n \t \n", r"_xml_whitespace_only.xml: .*(empty|not a valid)")
case("xml_empty_root", "an empty Shrike list: no Time, no parts", '<ParameterList name="Shrike"/>\n',
     r"_xml_empty_root.xml: Shrike: missing required sublist 'Time'")
case("xml_two_roots", "two top-level lists", GOOD + "\n" + GOOD, r"_xml_two_roots.xml: not a valid Teuchos XML parameter list: .*more than one root element")
case("xml_bad_attribute_quote", "an attribute without closing quote",
     tweak(GOOD, 'value="0.01"', 'value="0.01'), r"not a valid Teuchos XML parameter list")

# --- unknown or misplaced names ----------------------------------------------------------------
case("unknown_section", "a misspelled top-level list", tweak(GOOD, 'name="Time"', 'name="Timee"'),
     r"Shrike: unknown (parameter|sublist|list) 'Timee'", r"Did you mean 'Time'")
case("unknown_parameter_in_time", "a parameter that belongs to another list",
     tweak(GOOD, d("End Time", "0.01"), d("End Time", "0.01") + d("Spacing", "1")),
     r"Shrike/Time: unknown parameter 'Spacing'", r"Valid names here")
case("unknown_material_type", "a Material Type that does not exist",
     doc(materials=[L("aluminium", s("Type", "Steel"), d("Density", "1"))]),
     r"Shrike/Materials/aluminium: unknown Material Type 'Steel'", r"Valid Material types")
case("unknown_part_type", "a Part Type that does not exist", tweak(GOOD, s("Type", "SPH"), s("Type", "Particles")),
     r"Shrike/Parts/block: unknown Part Type 'Particles'", r"'SPH'")
case("unknown_bc_type", "a Boundary Condition Type that does not exist",
     doc(bcs=[L("wall", s("Type", "Wall"))]), r"Shrike/Boundary Conditions/wall: unknown Boundary Condition Type 'Wall'",
     r"'Rigid Wall'")
case("unknown_contact_type", "a Contact Type that does not exist",
     doc(contacts=[L("impact", s("Type", "Node to Surface"))], **FE), r"Shrike/Contacts/impact: unknown Contact Type 'Node to Surface'",
     r"'Particles to Surface'")
case("unknown_eos_type", "an EOS Type that does not exist",
     doc(materials=[L("aluminium", s("Type", "Fluid"), d("Density", "1e-6"), L("EOS", s("Type", "Gruneisen")))]),
     r"Shrike/Materials/aluminium/EOS: unknown EOS Type 'Gruneisen'", r"Mie-Gruneisen")
case("missing_type", "a material without Type",
     doc(materials=[L("aluminium", d("Density", "2.7e-6"))]), r"Shrike/Materials/aluminium: .*Type")
case("misspelled_parameter", "a misspelled material parameter",
     tweak(GOOD, "Young's Modulus", "Youngs Modulus"), r"unknown parameter 'Youngs Modulus'", r"Did you mean 'Young's Modulus'")
case("parameter_as_list", "a parameter given as a list",
     tweak(GOOD, d("End Time", "0.01"), L("End Time", d("Value", "1"))), r"Shrike/Time: .*End Time")

# --- wrong types -------------------------------------------------------------------------------
case("type_string_for_double", "End Time as a string", tweak(GOOD, 'type="double" value="0.01"', 'type="string" value="soon"'),
     r"Shrike/Time: parameter 'End Time' has type string", r"expected type=.double")
case("type_bool_for_double", "End Time as a bool", tweak(GOOD, 'type="double" value="0.01"', 'type="bool" value="true"'),
     r"Shrike/Time: parameter 'End Time' has type bool")
case("type_array_for_double", "Spacing as an array", tweak(GOOD, d("Spacing", "1"), a("Spacing", "{1, 1, 1}")),
     r"Shrike/Parts/block: parameter 'Spacing' has type Array")
case("type_double_for_array", "Lower Corner as a number", tweak(GOOD, a("Lower Corner", "{0, 0, 0}"), d("Lower Corner", "0")),
     r"Shrike/Parts/block: parameter 'Lower Corner' has type double")
case("type_double_for_int", "Max Steps as a double", tweak(GOOD, d("End Time", "0.01"), d("End Time", "0.01") + d("Max Steps", "2.5")),
     r"Shrike/Time: parameter 'Max Steps' has type double")
case("type_double_for_string", "Material as a number", tweak(GOOD, s("Material", "aluminium"), d("Material", "3")),
     r"Shrike/Parts/block: parameter 'Material' has type double")
case("bad_double_text", "a double that is not a number", tweak(GOOD, 'value="0.01"', 'value="1.0.0"'),
     r"_bad_double_text.xml: Shrike/Time: parameter 'End Time' \(type double\) = '1\.0\.0' is not a number")
case("bad_double_empty", "a double with an empty value", tweak(GOOD, 'value="0.01"', 'value=""'),
     r"_bad_double_empty.xml: Shrike/Time: parameter 'End Time' \(type double\) = '' is not a number")
case("bad_int_text", "an int that is not a number", tweak(GOOD, d("End Time", "0.01"), d("End Time", "0.01") + i("Max Steps", "many")),
     r"_bad_int_text.xml: Shrike/Time: parameter 'Max Steps' \(type int\) = 'many' is not a whole number")
case("bad_int_overflow", "an int beyond 32 bits", tweak(GOOD, d("End Time", "0.01"), d("End Time", "0.01") + i("Max Steps", "99999999999")),
     r"_bad_int_overflow.xml: Shrike/Time: parameter 'Max Steps' \(type int\) = '99999999999' does not fit a 32-bit int")
case("bad_bool_text", "a bool that is neither true nor false",
     doc(extra=[L("Parallel", b("Log", "maybe"))]), r"_bad_bool_text.xml: Shrike/Parallel: parameter 'Log' \(type bool\) = 'maybe' is not a bool: valid are true, false")
case("bad_array_text", "an array with a word in it", tweak(GOOD, 'value="{3, 3, 3}"', 'value="{3, three, 3}"'),
     r"_bad_array_text.xml: Shrike/Parts/block: parameter 'Upper Corner' .*component 2 'three' is not a number")
case("bad_array_two_components", "a vector with two components", tweak(GOOD, 'value="{3, 3, 3}"', 'value="{3, 3}"'),
     r"Shrike/Parts/block: parameter 'Upper Corner' .*3 components")
case("bad_array_four_components", "a vector with four components", tweak(GOOD, 'value="{3, 3, 3}"', 'value="{3, 3, 3, 3}"'),
     r"Shrike/Parts/block: parameter 'Upper Corner' .*3 components")
case("bad_array_unbraced", "an array without braces", tweak(GOOD, 'value="{3, 3, 3}"', 'value="3, 3, 3"'),
     r"_bad_array_unbraced.xml: Shrike/Parts/block: parameter 'Upper Corner' .* is not an array: write it as \{a, b, c\}")

# --- non-finite and huge values ----------------------------------------------------------------
case("nan_end_time", "End Time = nan", tweak(GOOD, 'value="0.01"', 'value="nan"'),
     r"Shrike/Time: parameter 'End Time' \(type double\) = 'nan' is not a finite number")
case("inf_end_time", "End Time = inf", tweak(GOOD, 'value="0.01"', 'value="inf"'),
     r"Shrike/Time: parameter 'End Time' \(type double\) = 'inf' is not a finite number")
case("nan_density", "Density = nan", doc(materials=[elastic(density="nan")]),
     r"Shrike/Materials/aluminium: parameter 'Density' \(type double\) = 'nan' is not a finite number")
case("inf_density", "Density = inf", doc(materials=[elastic(density="inf")]),
     r"Shrike/Materials/aluminium: parameter 'Density' \(type double\) = 'inf' is not a finite number")
case("nan_spacing", "Spacing = nan", tweak(GOOD, d("Spacing", "1"), d("Spacing", "nan")),
     r"Shrike/Parts/block: parameter 'Spacing' \(type double\) = 'nan' is not a finite number")
case("nan_in_vector", "a nan component of a corner", tweak(GOOD, 'value="{3, 3, 3}"', 'value="{3, nan, 3}"'),
     r"Shrike/Parts/block: parameter 'Upper Corner' has a non-finite component 2 'nan'")
case("inf_in_velocity", "an inf component of the initial velocity",
     doc(parts=[sph_box(extra=[a("Initial Velocity", "{inf, 0, 0}")])]),
     r"Shrike/Parts/block: parameter 'Initial Velocity' has a non-finite component 1 'inf'")
case("nan_poisson", "Poisson's ratio = nan", doc(materials=[elastic(nu="nan")]),
     r"Shrike/Materials/aluminium: parameter 'Poisson's Ratio' \(type double\) = 'nan' is not a finite number")
case("overflow_double", "a double beyond the range of doubles (1e400)", doc(materials=[elastic(E="1e400")]),
     r"Shrike/Materials/aluminium: parameter 'Young's Modulus' \(type double\) = '1e400' is not a finite number \(beyond the range of doubles\)")
case("huge_particle_count", "a box of 1e15 particles", doc(parts=[sph_box(spacing="1e-5", hi="{100, 100, 100}")]),
     r"Shrike/Parts/block: mesh generator particleBox 'block': would make [0-9.e+]+ particles, more than the 1e\+09 one part may have")
case("huge_element_count", "a hex box of 1e12 elements", doc(parts=[sph_box(), solid_box(cells="{10000, 10000, 10000}")]),
     r"Shrike/Parts/plate: mesh generator hexBox 'plate': would make [0-9.e+]+ nodes")
case("huge_shell_count", "a plate of 1e10 shells",
     doc(parts=[sph_box(), shell_plate().replace(i("Cells U", "2"), i("Cells U", "100000")).replace(i("Cells V", "2"), i("Cells V", "100000"))]),
     r"Shrike/Parts/skin: mesh generator shellPlate 'skin': would make [0-9.e+]+ nodes, more than the 1e\+09")
case("nan_gravity", "a nan gravity", doc(bcs=[L("g", s("Type", "Gravity"), a("Acceleration", "{0, 0, nan}"))]),
     r"Shrike/Boundary Conditions/g: parameter 'Acceleration' has a non-finite component 3 'nan'")
case("nan_min_time_step", "Min Time Step = nan", tweak(GOOD, d("End Time", "0.01"), d("End Time", "0.01") + d("Min Time Step", "nan")),
     r"Shrike/Time: parameter 'Min Time Step' \(type double\) = 'nan' is not a finite number")
case("nan_rpm", "a nan rotation rate",
     doc(materials=[elastic(), L("steel", s("Type", "Rigid"), d("Density", "7.8e-6"))],
         parts=[sph_box(), solid_box(material="steel", extra=[L("Rigid Body", d("RPM", "nan"))])]),
     r"Shrike/Parts/plate/Rigid Body: parameter 'RPM' \(type double\) = 'nan' is not a finite number")

# --- ranges ------------------------------------------------------------------------------------
case("negative_end_time", "End Time < 0", tweak(GOOD, 'value="0.01"', 'value="-1"'),
     r"Shrike/Time: parameter 'End Time' = -1 ms is out of range: allowed \(0, inf\]")
case("zero_end_time", "End Time = 0", tweak(GOOD, 'value="0.01"', 'value="0"'), r"Shrike/Time: parameter 'End Time' = 0( \S+)? is out of range: allowed")
case("negative_density", "Density < 0", doc(materials=[elastic(density="-2.7e-6")]),
     r"Shrike/Materials/aluminium: parameter 'Density' = -2.7e-06( \S+)? is out of range: allowed")
case("zero_density", "Density = 0", doc(materials=[elastic(density="0")]),
     r"Shrike/Materials/aluminium: parameter 'Density' = 0( \S+)? is out of range: allowed")
case("poisson_half", "Poisson's ratio = 0.5 (incompressible: infinite bulk modulus)", doc(materials=[elastic(nu="0.5")]),
     r"Shrike/Materials/aluminium: parameter 'Poisson's Ratio' = 0.5( \S+)? is out of range: allowed .*\(-1, 0.5\)")
case("poisson_above_half", "Poisson's ratio = 0.7", doc(materials=[elastic(nu="0.7")]),
     r"parameter 'Poisson's Ratio' = 0.7( \S+)? is out of range: allowed")
case("poisson_minus_one", "Poisson's ratio = -1", doc(materials=[elastic(nu="-1")]),
     r"parameter 'Poisson's Ratio' = -1( \S+)? is out of range: allowed")
case("zero_young", "Young's modulus = 0", doc(materials=[elastic(E="0")]), r"parameter 'Young's Modulus' = 0( \S+)? is out of range: allowed")
case("negative_young", "Young's modulus < 0", doc(materials=[elastic(E="-70")]), r"parameter 'Young's Modulus' = -70( \S+)? is out of range: allowed")
case("negative_yield", "Yield Stress < 0",
     doc(materials=[L("aluminium", s("Type", "Elastic-Plastic"), d("Density", "2.7e-6"), d("Young's Modulus", "70"),
                      d("Poisson's Ratio", "0.3"), d("Yield Stress", "-0.3"))]), r"parameter 'Yield Stress' = -0.3( \S+)? is out of range: allowed")
case("zero_spacing", "Spacing = 0 for a generated box", tweak(GOOD, d("Spacing", "1"), d("Spacing", "0")),
     r"Shrike/Parts/block: .*Spacing")
case("negative_spacing", "Spacing < 0", tweak(GOOD, d("Spacing", "1"), d("Spacing", "-1")),
     r"Shrike/Parts/block: parameter 'Spacing' = -1( \S+)? is out of range: allowed")
case("zero_cslh", "CSLH = 0", doc(parts=[sph_box(extra=[d("CSLH", "0")])]), r"Shrike/Parts/block: parameter 'CSLH' = 0( \S+)? is out of range: allowed")
case("zero_hmin", "HMIN = 0", doc(parts=[sph_box(extra=[d("HMIN", "0")])]), r"Shrike/Parts/block: parameter 'HMIN' = 0( \S+)? is out of range: allowed")
case("time_step_scale_zero", "Time Step Scale = 0", tweak(GOOD, d("End Time", "0.01"), d("End Time", "0.01") + d("Time Step Scale", "0")),
     r"Shrike/Time: parameter 'Time Step Scale' = 0( \S+)? is out of range: allowed")
case("time_step_scale_two", "Time Step Scale = 2", tweak(GOOD, d("End Time", "0.01"), d("End Time", "0.01") + d("Time Step Scale", "2")),
     r"Shrike/Time: parameter 'Time Step Scale' = 2( \S+)? is out of range: allowed")
case("max_steps_negative", "Max Steps = -5", tweak(GOOD, d("End Time", "0.01"), d("End Time", "0.01") + i("Max Steps", "-5")),
     r"Shrike/Time: parameter 'Max Steps' = -5( \S+)? is out of range: allowed")
case("negative_output_interval", "Output Interval < 0", doc(extra=[L("Output", d("Interval", "-1"))]),
     r"Shrike/Output: parameter 'Interval' = -1( \S+)? is out of range: allowed")
case("shell_zero_thickness", "Shell thickness 0", doc(parts=[sph_box(), shell_plate(thickness="0")]),
     r"Shrike/Parts/skin: parameter 'Thickness' = 0( \S+)? is out of range: allowed")
case("shell_eleven_points", "11 integration points", doc(parts=[sph_box(), shell_plate(extra=[i("Integration Points", "11")])]),
     r"Shrike/Parts/skin: parameter 'Integration Points' = 11( \S+)? is out of range: allowed .*\[1, 10\]")
case("hourglass_too_large", "Hourglass Coefficient 0.9", doc(parts=[sph_box(), solid_box(extra=[d("Hourglass Coefficient", "0.9")])]),
     r"Shrike/Parts/plate: parameter 'Hourglass Coefficient' = 0.9( \S+)? is out of range: allowed")
case("pressure_cutoff_positive", "a positive pressure cutoff", doc(materials=[elastic(extra=[d("Pressure Cutoff", "1")])]),
     r"parameter 'Pressure Cutoff' = 1( \S+)? is out of range: allowed")
case("ideal_gas_gamma_one", "ideal gas with gamma = 1",
     doc(materials=[L("aluminium", s("Type", "Fluid"), d("Density", "1e-9"), L("EOS", s("Type", "Ideal Gas"), d("Gamma", "1")))]),
     r"Shrike/Materials/aluminium/EOS: parameter 'Gamma' = 1( \S+)? is out of range: allowed")
case("mie_gruneisen_zero_c", "Mie-Gruneisen with C = 0",
     doc(materials=[L("aluminium", s("Type", "Fluid"), d("Density", "1e-6"), L("EOS", s("Type", "Mie-Gruneisen"), d("C", "0")))]),
     r"Shrike/Materials/aluminium/EOS: parameter 'C' = 0( \S+)? is out of range: allowed")
case("contact_stability_cap", "Stability Cap = 4 (the explicit limit)", doc(contacts=[contact(extra=[d("Stability Cap", "4")])], **FE),
     r"Shrike/Contacts/impact: parameter 'Stability Cap' = 4( \S+)? is out of range: allowed")
case("bad_choice_form", "SPH Form not among the choices", doc(extra=[L("SPH", s("Form", "Fancy"))]),
     r"Shrike/SPH: parameter 'Form' = 'Fancy'", r"Standard")
case("bad_choice_generate", "Generate not among the choices", tweak(GOOD, s("Generate", "Box"), s("Generate", "Cube")),
     r"Shrike/Parts/block: parameter 'Generate' = 'Cube'", r"'Box'")
case("bad_choice_motion", "Rigid Body Motion not among the choices",
     doc(materials=[elastic(), L("steel", s("Type", "Rigid"), d("Density", "7.8e-6"))],
         parts=[sph_box(), solid_box(material="steel", extra=[L("Rigid Body", s("Motion", "Spinning"))])]),
     r"Shrike/Parts/plate/Rigid Body: parameter 'Motion' = 'Spinning'", r"'Prescribed'")

# --- missing required --------------------------------------------------------------------------
case("missing_time", "no Time list", doc(time=None), r"Shrike: .*'Time'")
case("missing_end_time", "Time without End Time", doc(time=L("Time", d("Max Time Step", "1"))),
     r"Shrike/Time: .*'End Time'")
case("missing_parts", "no Parts list", L("Shrike", L("Materials", elastic()), TIME), r"defines no parts")
case("empty_parts", "an empty Parts list", L("Shrike", L("Materials", elastic()), L("Parts"), TIME), r"defines no parts")
case("missing_material_param", "a part without Material", tweak(GOOD, s("Material", "aluminium"), ""),
     r"Shrike/Parts/block: .*'Material'")
case("missing_density", "a material without Density", tweak(GOOD, d("Density", "2.7e-6"), ""),
     r"Shrike/Materials/aluminium: .*'Density'")
case("missing_eos_fluid", "a Fluid without its EOS", doc(materials=[L("aluminium", s("Type", "Fluid"), d("Density", "1e-6"))]),
     r"Shrike/Materials/aluminium: .*EOS")
case("missing_wall_normal", "a Rigid Wall without Normal", doc(bcs=[L("wall", s("Type", "Rigid Wall"), a("Point", "{0, 0, 0}"))]),
     r"Shrike/Boundary Conditions/wall: .*'Normal'")
case("missing_bc_set", "a Velocity condition without Set", doc(bcs=[L("fix", s("Type", "Velocity"))]),
     r"Shrike/Boundary Conditions/fix: .*'Set'")
case("missing_shell_thickness", "a shell without Thickness", doc(parts=[sph_box(), shell_plate().replace(d("Thickness", "1"), "")]),
     r"Shrike/Parts/skin: .*'Thickness'")
case("missing_generate_and_block", "a part with neither Block nor Generate",
     doc(parts=[L("block", s("Type", "SPH"), s("Material", "aluminium"))]),
     r"Shrike/Parts/block: give either 'Block' \(an Exodus SPHERE block\) or 'Generate' \(a lattice shape\)")

# --- contradictory -----------------------------------------------------------------------------
case("hmin_above_hmax", "HMIN > HMAX", doc(parts=[sph_box(extra=[d("HMIN", "3"), d("HMAX", "2")])]),
     r"Shrike/Parts/block: .*HMIN.*HMAX")
case("min_step_above_max_step", "Min Time Step > Max Time Step",
     doc(time=L("Time", d("End Time", "0.01"), d("Min Time Step", "1e-3"), d("Max Time Step", "1e-4"))),
     r"Shrike/Time: 'Min Time Step' = 0.001000 exceeds 'Max Time Step' = 0.000100")
case("box_lower_above_upper", "a generated box with Lower > Upper", doc(parts=[sph_box(lo="{3, 3, 3}", hi="{0, 0, 0}")]),
     r"Shrike/Parts/block: .*(Lower Corner|Upper Corner)")
case("solid_box_flat", "a hex box of zero thickness (zero-volume elements)", doc(parts=[sph_box(), solid_box(lo="{-2, -2, -1}", hi="{5, 5, -1}")]),
     r"Shrike/Parts/plate: .*(Lower Corner|Upper Corner|volume)")
case("solid_box_inverted", "a hex box with Lower > Upper (inverted elements)", doc(parts=[sph_box(), solid_box(lo="{5, 5, -0.5}", hi="{-2, -2, -2}")]),
     r"Shrike/Parts/plate: .*(Lower Corner|Upper Corner|inverted|negative)")
case("solid_cells_zero", "a hex box with 0 cells", doc(parts=[sph_box(), solid_box(cells="{0, 2, 1}")]),
     r"Shrike/Parts/plate: 'Cells' must hold whole numbers >= 1")
case("solid_cells_fraction", "a hex box with 1.5 cells", doc(parts=[sph_box(), solid_box(cells="{1.5, 2, 1}")]),
     r"Shrike/Parts/plate: 'Cells' must hold whole numbers >= 1")
case("shell_degenerate_plate", "a plate with parallel edges (zero-area shells)",
     doc(parts=[sph_box(), shell_plate().replace(a("Edge V", "{0, 7, 0}"), a("Edge V", "{7, 0, 0}"))]),
     r"Shrike/Parts/skin: mesh generator shellPlate 'skin': edgeU and edgeV must be non-zero and not parallel")
case("unknown_material_ref", "a part naming a material that does not exist", tweak(GOOD, s("Material", "aluminium"), s("Material", "steel")),
     r"Shrike/Parts/block: .*'steel'", r"'aluminium'")
case("duplicate_part_names", "two parts of the same name", doc(parts=[sph_box(), sph_box(lo="{10, 0, 0}", hi="{13, 3, 3}")]),
     r"_duplicate_part_names.xml: .*block")
case("duplicate_material_names", "two materials of the same name", doc(materials=[elastic(), elastic(E="80")]),
     r"_duplicate_material_names.xml: .*aluminium")
case("contact_unknown_master", "a contact naming a master part that does not exist", doc(contacts=[contact(masters="{wing}")], **FE),
     r"Shrike/Contacts/impact: .*'wing'", r"plate")
case("contact_unknown_slave", "a contact naming a slave part that does not exist", doc(contacts=[contact(slaves="{bird}")], **FE),
     r"Shrike/Contacts/impact: .*'bird'", r"block")
case("contact_master_is_sph", "an SPH part as master", doc(contacts=[contact(masters="{block}")], **FE),
     r"Shrike/Contacts/impact: .*'block'")
case("contact_slave_is_fe", "an FE part as slave", doc(contacts=[contact(slaves="{plate}")], **FE),
     r"Shrike/Contacts/impact: 'Slave Parts' names 'plate', which is an FE part")
case("contact_no_masters", "a contact without master parts", doc(contacts=[contact(masters="{}")], **FE),
     r"Shrike/Contacts/impact: .*Master Parts")
case("bc_unknown_set", "a Velocity condition on a set that does not exist",
     doc(bcs=[L("fix", s("Type", "Velocity"), s("Set", "clamp"))], **FE), r"Shrike/Boundary Conditions/fix: .*'clamp'", r"plate")
case("wall_zero_normal", "a Rigid Wall with a zero normal",
     doc(bcs=[L("wall", s("Type", "Rigid Wall"), a("Point", "{0, 0, 0}"), a("Normal", "{0, 0, 0}"))]),
     r"Shrike/Boundary Conditions/wall: .*Normal")
case("symmetry_zero_normal", "a Symmetry Plane with a zero normal",
     doc(bcs=[L("sym", s("Type", "Symmetry Plane"), a("Point", "{0, 0, 0}"), a("Normal", "{0, 0, 0}"))]),
     r"Shrike/Boundary Conditions/sym: .*Normal")
case("cylinder_zero_axis", "a generated cylinder with a zero axis",
     doc(parts=[L("block", s("Type", "SPH"), s("Material", "aluminium"), s("Generate", "Cylinder"), a("Center", "{0, 0, 0}"),
                  a("Axis", "{0, 0, 0}"), d("Radius", "2"), d("Length", "4"), d("Spacing", "1"))]),
     r"Shrike/Parts/block: .*Axis")
case("sphere_zero_radius", "a generated sphere of radius 0",
     doc(parts=[L("block", s("Type", "SPH"), s("Material", "aluminium"), s("Generate", "Sphere"), a("Center", "{0, 0, 0}"),
                  d("Radius", "0"), d("Spacing", "1"))]), r"Shrike/Parts/block: .*Radius")
case("rigid_sph_part", "an SPH part of a Rigid material",
     doc(materials=[L("aluminium", s("Type", "Rigid"), d("Density", "2.7e-6"))]), r"Shrike/Parts/block: material 'aluminium' is Rigid: rigid bodies are FE parts")
case("block_and_generate", "a part with both Block and Generate",
     doc(parts=[sph_box(extra=[s("Block", "ball")])], mesh="meshes/good.e"), r"Shrike/Parts/block: give either 'Block' = 'ball' or Generate = 'Box', not both")
case("limits_one_corner", "a bounding box with one corner only",
     doc(extra=[L("Limits", a("Bounding Box Lower Corner", "{-10, -10, -10}"))]),
     r"Shrike/Limits: 'Bounding Box Lower Corner' is given without 'Bounding Box Upper Corner'")
case("limits_inverted", "a bounding box with lower > upper",
     doc(extra=[L("Limits", a("Bounding Box Lower Corner", "{10, -10, -10}"), a("Bounding Box Upper Corner", "{-10, 10, 10}"))]),
     r"Shrike/Limits: 'Bounding Box Upper Corner' must be larger")
case("initial_penetration_error", "an SPH box inside the plate with Initial Penetration = Error",
     doc(parts=[sph_box(), solid_box(lo="{-2, -2, -2}", hi="{5, 5, 1.5}")], contacts=[contact(extra=[s("Initial Penetration", "Error")])]),
     r"Shrike/Contacts/impact: contact 'impact': [0-9]+ particle\(s\) inside the master surface at t = 0", mode="run")

# --- meshes ------------------------------------------------------------------------------------
MESH_SPH = dict(parts=[L("block", s("Type", "SPH"), s("Material", "aluminium"), s("Block", "ball"))])
MESH_FE = dict(parts=[L("block", s("Type", "SPH"), s("Material", "aluminium"), s("Block", "ball")),
                      L("plate", s("Type", "Solid"), s("Material", "aluminium"), s("Block", "plate"))])
for name, what, *expect in [
    ("missing", "a mesh file that does not exist", r"meshes/missing.e': cannot open it", r"Shrike/Mesh/File"),
    ("empty", "an empty mesh file", r"meshes/empty.e': .*(empty|truncated|not)", r"Shrike/Mesh/File"),
    ("text", "a text file as mesh", r"meshes/text.e': .*not", r"Shrike/Mesh/File"),
    ("directory", "a directory as mesh", r"meshes/directory.e'.*director", r"Shrike/Mesh/File"),
    ("truncated_header", "a mesh cut inside its header", r"meshes/truncated_header.e': .*(truncated|corrupt)"),
    ("truncated_half", "a mesh cut in half", r"meshes/truncated_half.e': .*(truncated|corrupt)"),
    ("truncated_one_byte", "a mesh one byte short", r"meshes/truncated_one_byte.e': .*(truncated|corrupt)"),
    ("zeros", "a mesh of zero bytes", r"meshes/zeros.e': .*(not|corrupt)"),
    ("random", "random bytes", r"meshes/random.e': .*(not|corrupt)"),
    ("header_garbled", "a mesh whose header bytes are overwritten", r"meshes/header_garbled.e': .*(corrupt|truncated|not)"),
    ("hdf5_truncated", "a netCDF-4 (HDF5) mesh cut in half", r"meshes/hdf5_truncated.e': .*(corrupt|truncated)"),
    ("hdf5_garbage", "an HDF5 signature followed by garbage", r"meshes/hdf5_garbage.e': (not a readable Exodus II file|.*corrupt)"),
    ("no_coordinates", "a netCDF file without Exodus variables", r"meshes/no_coordinates.e': node coordinates: the file has no variable 'coordx'"),
    ("inverted", "a hex8 element with negative volume (faces swapped)", r"meshes/inverted.e|Shrike/Parts/plate", r"(inverted|negative)"),
    ("zero_volume", "a hex8 element with zero volume", r"meshes/zero_volume.e|Shrike/Parts/plate", r"(zero|volume|degenerate)"),
    ("dup_node_ids", "two nodes with the same id", r"meshes/dup_node_ids.e': node id 1 appears twice"),
    ("dup_elem_ids", "two elements with the same id", r"meshes/dup_elem_ids.e': element id 29 appears twice"),
    ("conn_out_of_range", "a connectivity entry beyond the node count", r"meshes/conn_out_of_range.e': .*node"),
    ("conn_zero", "a connectivity entry 0 (ids are 1-based)", r"meshes/conn_zero.e': .*node"),
    ("nan_coords", "a NaN coordinate", r"meshes/nan_coords.e': .*(finite|nan|NaN)"),
    ("inf_coords", "an infinite coordinate", r"meshes/inf_coords.e': .*(finite|inf)"),
    ("tetra", "a TETRA4 block (unsupported)", r"TETRA4?", r"(HEX8|SPHERE|SHELL4)"),
    ("wedge", "a WEDGE6 block (unsupported)", r"WEDGE6?", r"(HEX8|SPHERE|SHELL4)"),
    ("bad_type_name", "an element type name that is no Exodus type", r"BOGUS"),
    ("npe_mismatch", "HEX8 with 4 nodes per element", r"meshes/npe_mismatch.e': .*(node|HEX)"),
    ("dup_block_names", "two blocks of the same name", r"meshes/dup_block_names.e': blocks 1 and 2 have the same name 'plate'"),
    ("sphere_no_volume", "a SPHERE block without the volume attribute", r"(volume|attribute)"),
    ("sphere_negative_volume", "a SPHERE block with negative volumes", r"(volume)"),
    ("sphere_nan_volume", "a SPHERE block with NaN volumes", r"(volume|finite|nan)"),
    ("nodeset_out_of_range", "a node set entry beyond the node count", r"meshes/nodeset_out_of_range.e': .*node set"),
    ("empty_block", "a part on an empty block", r"Shrike/Parts/plate: block 'plate' \(id 2\) is empty: it has no elements"),
]:
    parts = MESH_FE if name in ("inverted", "zero_volume", "tetra", "wedge", "bad_type_name", "npe_mismatch",
                                "dup_block_names", "empty_block") else MESH_SPH
    case("mesh_" + name, what, doc(mesh=f"meshes/{name}.e", **parts), *expect)
case("mesh_sph_on_hex_block", "an SPH part on a HEX8 block (without Fill Block)",
     doc(mesh="meshes/good.e", parts=[L("block", s("Type", "SPH"), s("Material", "aluminium"), s("Block", "plate"))]),
     r"Shrike/Parts/block: .*'plate'.*(HEX8|SPHERE)")
case("mesh_solid_on_sphere_block", "a Solid part on a SPHERE block",
     doc(mesh="meshes/good.e", parts=[L("block", s("Type", "Solid"), s("Material", "aluminium"), s("Block", "ball"))]),
     r"Shrike/Parts/block: .*'ball'.*(HEX8|SPHERE)")
case("mesh_shell_on_hex_block", "a Shell part on a HEX8 block",
     doc(mesh="meshes/good.e", parts=[L("skin", s("Type", "Shell"), s("Material", "aluminium"), d("Thickness", "1"), s("Block", "plate"))]),
     r"Shrike/Parts/skin: .*'plate'.*(HEX8|SHELL4)")
case("mesh_block_used_twice", "two parts on the same block",
     doc(mesh="meshes/good.e", parts=[L("a", s("Type", "SPH"), s("Material", "aluminium"), s("Block", "ball")),
                                      L("b", s("Type", "SPH"), s("Material", "aluminium"), s("Block", "ball"))]),
     r"Shrike/Parts/b: block 'ball' is already the part 'a'")
case("mesh_block_without_mesh", "a part naming a Block when the input has no Mesh",
     doc(parts=[L("block", s("Type", "SPH"), s("Material", "aluminium"), s("Block", "ball"))]), r"Shrike/Parts/block: .*(Mesh|mesh)")
case("mesh_bc_unknown_nodeset", "a Velocity condition on a node set the mesh does not have",
     doc(mesh="meshes/good.e", bcs=[L("fix", s("Type", "Velocity"), s("Set", "plate_xmn"))], **MESH_FE),
     r"Shrike/Boundary Conditions/fix: .*'plate_xmn'", r"plate_xmin")
case("contact_unknown_side_set", "a contact naming a side set the mesh does not have",
     doc(mesh="meshes/good.e", contacts=[contact(masters="{}", extra=[sa("Master Side Sets", "{plate_top}")])], **MESH_FE),
     r"Shrike/Contacts/impact: parameter 'Master Side Sets' names 'plate_top', which is not a side set of the mesh",
     r"Side sets: 'plate_surface' \(id 1\), 'plate_xmin' \(id 2\)", r"'plate_zmax' \(id 7\)")
case("contact_side_set_without_mesh", "a contact naming a side set when the input has no Mesh",
     doc(contacts=[contact(masters="{}", extra=[sa("Master Side Sets", "{top}")])], **FE),
     r"Shrike/Contacts/impact: parameter 'Master Side Sets' names 'top', which is not a side set of the mesh",
     r"no mesh was given: set Mesh/File")
case("contact_nodes_unknown_node_set", "an FE-FE contact naming a slave node set the mesh does not have",
     doc(mesh="meshes/good.e", contacts=[L("impact", s("Type", "Nodes to Surface"), sa("Slave Node Sets", "{plate_zmx}"),
                                           sa("Master Side Sets", "{plate_zmin}"))], **MESH_FE),
     r"Shrike/Contacts/impact: parameter 'Slave Node Sets' names 'plate_zmx', which is not a node set of the mesh",
     r"Did you mean 'plate_zmax'")
case("contact_nodes_side_sets_overlap", "an FE-FE contact whose slave and master side sets share faces",
     doc(mesh="meshes/good.e", contacts=[L("impact", s("Type", "Nodes to Surface"), sa("Slave Side Sets", "{plate_surface}"),
                                           sa("Master Side Sets", "{7}"))], **MESH_FE),
     r"Shrike/Contacts/impact: 4 face\(s\) are both slave faces", r"'Self Contact' = true")

# --- output ------------------------------------------------------------------------------------
case("output_dir_is_file", "an output directory below a regular file", doc(extra=[L("Output", s("Directory", "/dev/null/out"))]),
     r"Shrike/Output/Directory: cannot create the output directory '/dev/null/out'", mode="run")
case("output_dir_unwritable", "an output directory in /proc", doc(extra=[L("Output", s("Directory", "/proc/shrike_out"))]),
     r"Shrike/Output/Directory: cannot create the output directory '/proc/shrike_out'", mode="run")
case("output_prefix_slash", "a Prefix into a directory that does not exist",
     doc(extra=[L("Output", s("Directory", "out/prefix_slash"), s("Prefix", "no/such/dir/run"))]),
     r"Shrike/Output/(Directory|Prefix): ", mode="run")


# --- clipped lattices, contact damping ---------------------------------------------------------
case("sph_clip_inverted", "a clip box whose upper corner is below its lower corner in z",
     doc(parts=[sph_box(extra=[a("Clip Lower Corner", "{-1, -1, 2}"), a("Clip Upper Corner", "{4, 4, 1}")])]),
     r"Shrike/Parts/block: 'Clip Upper Corner' must exceed 'Clip Lower Corner' in x, y and z")
case("sph_clip_empty", "a clip box that holds none of the generated particles",
     doc(parts=[sph_box(extra=[a("Clip Lower Corner", "{10, 10, 10}")])]),
     r"Shrike/Parts/block: Generate = 'Box' produced no particles inside the box 'Clip Lower Corner'")
case("contact_damping_above_one", "contact damping above critical",
     doc(contacts=[contact(extra=[d("Damping", "1.5")])], **FE),
     r"Shrike/Contacts/impact.*Damping", r"1\.5")

# --- parallel ------------------------------------------------------------------------------------
case("parallel_balance_by_unknown", "a re-balancing criterion that does not exist",
     doc(extra=[L("Parallel", s("Balance By", "Speed"))]),
     r"Shrike/Parallel.*Balance By", r"Speed", r"Work", r"Time")


# --- issue 18: values that got through ---------------------------------------------------------
case("cslh_huge", "CSLH = 1e6 (a million spacings of support)", doc(parts=[sph_box(extra=[d("CSLH", "1e6")])]),
     r"Shrike/Parts/block: parameter 'CSLH' = 1000000( \S+)? is out of range: allowed \[0\.5, 3\]")
case("mesh_sphere_inf_volume", "a SPHERE block with infinite volumes",
     doc(mesh="meshes/sphere_inf_volume.e", **MESH_SPH),
     r"Shrike/Parts/.*particle 1 of block '[a-z]+' has the volume inf \(its Exodus attribute 2 'volume'\)",
     r"positive and finite")
case("part_beyond_memory", "a lattice of 4.2e8 particles (spacing far too fine): refused before allocating",
     doc(parts=[sph_box(spacing="0.004")]),
     r"would make 4\.2.e\+08 particles, about [0-9.]+ GiB while the model is built on every rank, more than this machine's memory")
case("velocity_1e300", "an initial velocity of 1e300: finite fields, infinite kinetic energy",
     doc(parts=[sph_box(extra=[a("Initial Velocity", "{1e300, 0, 0}")])]),
     r"run stopped: the global sum 'kinetic_energy' is inf at step 0", exit=2, mode="run")
case("hourglass_stiffness_too_large", "a stiffness hourglass coefficient of 0.3 (allowed up to 0.15)",
     doc(parts=[sph_box(), solid_box(extra=[s("Hourglass Type", "Stiffness"), d("Hourglass Coefficient", "0.3")])]),
     r"Shrike/Parts/plate: parameter 'Hourglass Coefficient' = 0.3 is out of range for Hourglass Type = 'Stiffness': allowed \(0, 0.15\]")
case("shell_hourglass_stiffness_zero", "a shell stiffness hourglass coefficient of 0 (no control at all)",
     doc(parts=[sph_box(), shell_plate(extra=[s("Hourglass Type", "Stiffness"), d("Hourglass Coefficient", "0")])]),
     r"Shrike/Parts/skin: parameter 'Hourglass Coefficient' = 0 is out of range for Hourglass Type = 'Stiffness': allowed \(0, 0.15\]")
case("nodes_eroding_side_sets", "an eroding Nodes to Surface contact with a master side set (its faces cannot follow the erosion)",
     doc(parts=[solid_box(name="block", lo="{0, 0, 0}", hi="{3, 3, 3}", cells="{1, 1, 1}"), solid_box()],
         contacts=[L("impact", s("Type", "Nodes to Surface"), sa("Slave Parts", "{block}"),
                     sa("Master Side Sets", "{plate_zmax}"), b("Eroding", "true"))]),
     r"Shrike/Contacts/impact: 'Eroding' needs the surfaces as parts: the faces of 'Master Side Sets' cannot follow the erosion")

# --- Exodus files as other writers make them (issue 19 §2) -------------------------------------
case("mesh_two_d", "a 2-D Exodus file (num_dim 2)", doc(mesh="meshes/two_d.e", **MESH_SPH),
     r"meshes/two_d.e': is a 2-D mesh \(num_dim = 2\): Shrike reads 3-D meshes only")
case("mesh_sphere_one_unnamed_attribute", "a SPHERE block with one unnamed attribute (the radius) and no Spacing",
     doc(mesh="meshes/sphere_one_unnamed_attribute.e", **MESH_SPH),
     r"Shrike/Parts/block: SPHERE block 'ball' has one unnamed attribute, which by position is the radius, not the volume: give 'Spacing'")


def main():
    os.makedirs(OUT, exist_ok=True)
    for f in os.listdir(OUT):
        if f.endswith(".xml"):
            os.remove(os.path.join(OUT, f))
    n = 0
    for k, c in enumerate(x for x in CASES if x is not None):
        name, what, text, expect, exit_, mode = c
        n += 1
        fn = os.path.join(OUT, f"{n:03d}_{name}.xml")
        head = f"<!-- Bad input ({name}): {what}. -->\n"
        for e in expect:
            assert "--" not in e, e
            head += f"<!-- expect: {e} -->\n"
        if exit_ != 1:
            head += f"<!-- exit: {exit_} -->\n"
        if mode != "check":
            head += f"<!-- mode: {mode} -->\n"
        with open(fn, "wb") as f:
            f.write(head.encode())
            if text is None:  # binary
                f.write(bytes(range(256)) * 4)
            else:
                f.write(text.encode())
                if not text.endswith("\n"):
                    f.write(b"\n")
    print(f"{n} cases in {os.path.normpath(OUT)}")


if __name__ == "__main__":
    main()
