// Parameters: what a component declares (Spec), and what it reads once validated (Params).
//
// A component declares its valid parameters with doc strings and units in a Spec; the input is
// a Teuchos XML parameter list that is validated against the Specs of the components it names
// before anything runs (Teuchos' validateParametersAndSetDefaults, plus our own checks for the
// messages users need: the closest valid name, the allowed range). Teuchos stays inside
// Parameters.cpp so that including this header is cheap.
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace Teuchos {
class ParameterList;
}

namespace shrike {

enum class ParamType { Double, Integer, Boolean, String, Vec3, StringArray, RealArray };
const char* teuchosTypeName(ParamType t);

// One declared parameter.
struct Param {
  std::string name;
  ParamType type = ParamType::Double;
  std::string doc;
  std::string unit;  // "" for dimensionless
  bool required = false;
  double realDefault = 0;
  int intDefault = 0;
  bool boolDefault = false;
  std::string stringDefault;
  std::array<double, 3> vecDefault{0, 0, 0};
  std::vector<std::string> arrayDefault;
  std::vector<double> realsDefault;  // RealArray: any length
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool loOpen = false, hiOpen = false;
  std::vector<std::string> choices;  // for strings: the only valid values

  // Allowed range; `open` excludes the bound itself.
  Param& min(double v, bool open = false) {
    lo = v;
    loOpen = open;
    return *this;
  }
  Param& max(double v, bool open = false) {
    hi = v;
    hiOpen = open;
    return *this;
  }
  Param& positive() { return min(0, true); }
  Param& nonNegative() { return min(0, false); }
  Param& oneOf(std::vector<std::string> c) {
    choices = std::move(c);
    return *this;
  }
  std::string rangeText() const;  // "(0, inf)", "[0, 1]"
  std::string defaultText() const;
};

// How a sublist of a Spec is validated.
enum class SublistKind {
  Fixed,      // a sublist with its own Spec
  Component,  // a sublist selecting one registered component of a kind by its "Type"
  Instances,  // a sublist whose every sublist is a named instance of a component kind
};

struct SublistSpec;

// The valid parameters of one component or of one fixed part of the input.
class Spec {
 public:
  Spec() = default;
  explicit Spec(std::string doc) : doc_(std::move(doc)) {}

  Param& real(const std::string& name, double def, const std::string& unit, const std::string& doc);
  Param& realRequired(const std::string& name, const std::string& unit, const std::string& doc);
  Param& integer(const std::string& name, int def, const std::string& doc);
  Param& boolean(const std::string& name, bool def, const std::string& doc);
  Param& string(const std::string& name, const std::string& def, const std::string& doc);
  Param& stringRequired(const std::string& name, const std::string& doc);
  Param& vec3(const std::string& name, std::array<double, 3> def, const std::string& unit,
              const std::string& doc);
  Param& vec3Required(const std::string& name, const std::string& unit, const std::string& doc);
  Param& strings(const std::string& name, std::vector<std::string> def, const std::string& doc);
  // A list of numbers of any length (Array(double)), each finite and within min/max.
  Param& reals(const std::string& name, std::vector<double> def, const std::string& unit,
               const std::string& doc);

  void sublist(const std::string& name, Spec spec, bool required = false);
  void component(const std::string& name, const std::string& kind, const std::string& doc,
                 bool required = true);
  void instances(const std::string& name, const std::string& kind, const std::string& doc);
  // Every sublist not otherwise declared is allowed and validated by `spec` (e.g. named blocks).
  void anySublist(Spec spec, const std::string& doc);

  const std::string& doc() const { return doc_; }
  const std::vector<Param>& params() const { return params_; }
  const std::vector<SublistSpec>& sublists() const { return sublists_; }
  const SublistSpec* anySublist() const;
  const Param* find(const std::string& name) const;
  const SublistSpec* findSublist(const std::string& name) const;

 private:
  Param& add(Param p);
  std::string doc_;
  std::vector<Param> params_;
  std::vector<SublistSpec> sublists_;
  std::shared_ptr<SublistSpec> any_;
};

struct SublistSpec {
  std::string name;
  SublistKind kind = SublistKind::Fixed;
  std::string componentKind;  // for Component and Instances
  std::string doc;
  bool required = false;
  std::shared_ptr<Spec> spec;  // for Fixed
};

// A validated parameter list (or a sublist of one), read-only. Cheap to copy.
class Params {
 public:
  Params();
  Params(std::shared_ptr<Teuchos::ParameterList> root, const Teuchos::ParameterList* list,
         std::string path, std::string file);

  double real(const std::string& name) const;
  int integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  std::string string(const std::string& name) const;
  std::array<double, 3> vec3(const std::string& name) const;
  std::vector<std::string> strings(const std::string& name) const;
  std::vector<double> reals(const std::string& name) const;
  bool has(const std::string& name) const;  // a parameter or sublist of that name is present
  // True when the input set this parameter itself (not filled in from the default).
  bool given(const std::string& name) const;

  Params sublist(const std::string& name) const;
  bool hasSublist(const std::string& name) const;
  std::vector<std::string> sublistNames() const;  // in input order

  const std::string& path() const { return path_; }  // "Shrike->Materials->bird"
  const std::string& file() const { return file_; }
  std::string name() const;  // last element of the path

  // An InputError naming the file and this list's path (for consistency checks of a component).
  [[noreturn]] void fail(const std::string& message) const;

  const Teuchos::ParameterList& teuchos() const { return *list_; }

 private:
  std::shared_ptr<Teuchos::ParameterList> root_;
  const Teuchos::ParameterList* list_ = nullptr;
  std::string path_, file_;
};

// Parses XML text (as read from `file`) into a parameter list; InputError on malformed XML.
std::shared_ptr<Teuchos::ParameterList> parseXml(const std::string& text, const std::string& file);

// Validates `list` in place against `spec` (defaults filled in, recursively, components looked up
// in the Registry) and returns the validated view. Throws InputError naming file, path,
// parameter, value and the valid choices.
Params validate(std::shared_ptr<Teuchos::ParameterList> list, const Spec& spec,
                const std::string& file);

// The list as XML text (the resolved input written next to the output).
std::string toXml(const Params& p);

}  // namespace shrike
