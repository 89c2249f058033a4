#include "core/Parameters.hpp"

#include <Teuchos_Array.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Teuchos_StringInputSource.hpp>
#include <Teuchos_XMLObject.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>

#include <cerrno>
#include <climits>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "core/Error.hpp"
#include "core/Registry.hpp"

namespace shrike {

const char* teuchosTypeName(ParamType t) {
  switch (t) {
    case ParamType::Double:
      return "double";
    case ParamType::Integer:
      return "int";
    case ParamType::Boolean:
      return "bool";
    case ParamType::String:
      return "string";
    case ParamType::Vec3:
      return "Array(double)";
    case ParamType::StringArray:
      return "Array(string)";
    case ParamType::RealArray:
      return "Array(double)";
  }
  return "?";
}

namespace {
std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}
}  // namespace

std::string Param::rangeText() const {
  return std::string(loOpen ? "(" : "[") + number(lo) + ", " + number(hi) + (hiOpen ? ")" : "]");
}

std::string Param::defaultText() const {
  if (required) return "required";
  switch (type) {
    case ParamType::Double:
      return number(realDefault);
    case ParamType::Integer:
      return std::to_string(intDefault);
    case ParamType::Boolean:
      return boolDefault ? "true" : "false";
    case ParamType::String:
      return "\"" + stringDefault + "\"";
    case ParamType::Vec3:
      return "{" + number(vecDefault[0]) + ", " + number(vecDefault[1]) + ", " +
             number(vecDefault[2]) + "}";
    case ParamType::StringArray: {
      std::string s = "{";
      for (size_t i = 0; i < arrayDefault.size(); ++i) s += (i ? ", " : "") + arrayDefault[i];
      return s + "}";
    }
    case ParamType::RealArray: {
      std::string s = "{";
      for (size_t i = 0; i < realsDefault.size(); ++i)
        s += (i ? ", " : "") + number(realsDefault[i]);
      return s + "}";
    }
  }
  return "";
}

// ---------------------------------------------------------------------------------- Spec ---

Param& Spec::add(Param p) {
  for (const auto& q : params_)
    if (q.name == p.name) throw std::logic_error("parameter '" + p.name + "' declared twice");
  params_.push_back(std::move(p));
  return params_.back();
}

Param& Spec::real(const std::string& name, double def, const std::string& unit,
                  const std::string& doc) {
  Param p;
  p.name = name, p.type = ParamType::Double, p.realDefault = def, p.unit = unit, p.doc = doc;
  return add(p);
}
Param& Spec::realRequired(const std::string& name, const std::string& unit,
                          const std::string& doc) {
  Param& p = real(name, 0, unit, doc);
  p.required = true;
  return p;
}
Param& Spec::integer(const std::string& name, int def, const std::string& doc) {
  Param p;
  p.name = name, p.type = ParamType::Integer, p.intDefault = def, p.doc = doc;
  return add(p);
}
Param& Spec::boolean(const std::string& name, bool def, const std::string& doc) {
  Param p;
  p.name = name, p.type = ParamType::Boolean, p.boolDefault = def, p.doc = doc;
  return add(p);
}
Param& Spec::string(const std::string& name, const std::string& def, const std::string& doc) {
  Param p;
  p.name = name, p.type = ParamType::String, p.stringDefault = def, p.doc = doc;
  return add(p);
}
Param& Spec::stringRequired(const std::string& name, const std::string& doc) {
  Param& p = string(name, "", doc);
  p.required = true;
  return p;
}
Param& Spec::vec3(const std::string& name, std::array<double, 3> def, const std::string& unit,
                  const std::string& doc) {
  Param p;
  p.name = name, p.type = ParamType::Vec3, p.vecDefault = def, p.unit = unit, p.doc = doc;
  return add(p);
}
Param& Spec::vec3Required(const std::string& name, const std::string& unit,
                          const std::string& doc) {
  Param& p = vec3(name, {0, 0, 0}, unit, doc);
  p.required = true;
  return p;
}
Param& Spec::strings(const std::string& name, std::vector<std::string> def,
                     const std::string& doc) {
  Param p;
  p.name = name, p.type = ParamType::StringArray, p.arrayDefault = std::move(def), p.doc = doc;
  return add(p);
}

Param& Spec::reals(const std::string& name, std::vector<double> def, const std::string& unit,
                   const std::string& doc) {
  Param p;
  p.name = name, p.type = ParamType::RealArray, p.realsDefault = std::move(def), p.unit = unit;
  p.doc = doc;
  return add(p);
}

void Spec::sublist(const std::string& name, Spec spec, bool required) {
  sublists_.push_back({name, SublistKind::Fixed, "", spec.doc(), required,
                       std::make_shared<Spec>(std::move(spec))});
}
void Spec::component(const std::string& name, const std::string& kind, const std::string& doc,
                     bool required) {
  sublists_.push_back({name, SublistKind::Component, kind, doc, required, nullptr});
}
void Spec::instances(const std::string& name, const std::string& kind, const std::string& doc) {
  sublists_.push_back({name, SublistKind::Instances, kind, doc, false, nullptr});
}
void Spec::anySublist(Spec spec, const std::string& doc) {
  any_ = std::make_shared<SublistSpec>(SublistSpec{"*", SublistKind::Fixed, "", doc, false,
                                                   std::make_shared<Spec>(std::move(spec))});
}
const SublistSpec* Spec::anySublist() const {
  return any_.get();
}

const Param* Spec::find(const std::string& name) const {
  for (const auto& p : params_)
    if (p.name == name) return &p;
  return nullptr;
}
const SublistSpec* Spec::findSublist(const std::string& name) const {
  for (const auto& s : sublists_)
    if (s.name == name) return &s;
  return nullptr;
}

// -------------------------------------------------------------------------------- Params ---

Params::Params() = default;
Params::Params(std::shared_ptr<Teuchos::ParameterList> root, const Teuchos::ParameterList* list,
               std::string path, std::string file)
    : root_(std::move(root)), list_(list), path_(std::move(path)), file_(std::move(file)) {}

namespace {
template <class T>
const T& getOrThrow(const Teuchos::ParameterList* l, const std::string& path,
                    const std::string& name) {
  if (!l || !l->isType<T>(name))
    throw std::logic_error(path + ": parameter '" + name +
                           "' read but not declared (or of another type) - a program error");
  return l->get<T>(name);
}
}  // namespace

double Params::real(const std::string& n) const {
  return getOrThrow<double>(list_, path_, n);
}
int Params::integer(const std::string& n) const {
  return getOrThrow<int>(list_, path_, n);
}
bool Params::boolean(const std::string& n) const {
  return getOrThrow<bool>(list_, path_, n);
}
std::string Params::string(const std::string& n) const {
  return getOrThrow<std::string>(list_, path_, n);
}
std::array<double, 3> Params::vec3(const std::string& n) const {
  const auto& a = getOrThrow<Teuchos::Array<double>>(list_, path_, n);
  return {a[0], a[1], a[2]};
}
std::vector<double> Params::reals(const std::string& n) const {
  const auto& a = getOrThrow<Teuchos::Array<double>>(list_, path_, n);
  return std::vector<double>(a.begin(), a.end());
}
std::vector<std::string> Params::strings(const std::string& n) const {
  const auto& a = getOrThrow<Teuchos::Array<std::string>>(list_, path_, n);
  return std::vector<std::string>(a.begin(), a.end());
}
bool Params::has(const std::string& n) const {
  return list_ && list_->isParameter(n);
}
bool Params::given(const std::string& n) const {
  return has(n) && !list_->getEntry(n).isDefault();
}
bool Params::hasSublist(const std::string& n) const {
  return list_ && list_->isSublist(n);
}

Params Params::sublist(const std::string& n) const {
  if (!hasSublist(n))
    throw std::logic_error(path_ + ": sublist '" + n + "' read but absent - a program error");
  return Params(root_, &list_->sublist(n), path_ + "/" + n, file_);
}

std::vector<std::string> Params::sublistNames() const {
  std::vector<std::string> out;
  if (!list_) return out;
  for (auto it = list_->begin(); it != list_->end(); ++it)
    if (list_->entry(it).isList()) out.push_back(list_->name(it));
  return out;
}

std::string Params::name() const {
  auto pos = path_.rfind('/');
  return pos == std::string::npos ? path_ : path_.substr(pos + 1);
}

void Params::fail(const std::string& message) const {
  throw InputError(file_ + ": " + path_ + ": " + message);
}

// ----------------------------------------------------------------------------- XML input ---

namespace {
// Teuchos' XML reader accepts "1.0.0" as 1, "many" as an int 0, "{3, three}" as {3, 0} and lets a
// second parameter of a name replace the first. Every element is checked here first, strictly,
// so that a message names the list path and the parameter.
struct XmlScan {
  std::string file;

  [[noreturn]] void fail(const std::string& path, const std::string& msg) const {
    throw InputError(file + ": " + path + ": " + msg);
  }

  static std::string trim(const std::string& v) {
    const auto a = v.find_first_not_of(" \t\r\n");
    if (a == std::string::npos) return "";
    return v.substr(a, v.find_last_not_of(" \t\r\n") - a + 1);
  }
  // A whole finite number, nothing before or after it.
  static bool isDouble(const std::string& text, double& out) {
    const std::string t = trim(text);
    if (t.empty()) return false;
    char* end = nullptr;
    errno = 0;
    out = std::strtod(t.c_str(), &end);
    return end == t.c_str() + t.size();
  }

  void value(const std::string& path, const std::string& name, const std::string& type,
             const std::string& v) const {
    const std::string what = "parameter '" + name + "' (type " + type + ") = '" + v + "'";
    double x = 0;
    if (type == "double") {
      if (!isDouble(v, x)) fail(path, what + " is not a number");
      if (!std::isfinite(x))
        fail(path, what + " is not a finite number" +
                       (errno == ERANGE ? " (beyond the range of doubles)" : ""));
    } else if (type == "int") {
      const std::string t = trim(v);
      char* end = nullptr;
      errno = 0;
      const long long n = t.empty() ? 0 : std::strtoll(t.c_str(), &end, 10);
      if (t.empty() || end != t.c_str() + t.size()) fail(path, what + " is not a whole number");
      if (errno == ERANGE || n < INT_MIN || n > INT_MAX)
        fail(path, what + " does not fit a 32-bit int");
    } else if (type == "bool") {
      std::string t = trim(v);
      for (auto& c : t) c = char(std::tolower((unsigned char)c));
      if (t != "true" && t != "false" && t != "yes" && t != "no" && t != "1" && t != "0")
        fail(path, what + " is not a bool: valid are true, false (also yes, no, 1, 0)");
    } else if (type == "Array(double)" || type == "Array(string)") {
      const std::string t = trim(v);
      if (t.size() < 2 || t.front() != '{' || t.back() != '}')
        fail(path, what + " is not an array: write it as {a, b, c}");
      if (type == "Array(double)") {
        const std::string inner = trim(t.substr(1, t.size() - 2));
        if (inner.empty()) return;
        size_t k = 0;
        int component = 1;
        while (true) {
          const size_t comma = inner.find(',', k);
          const std::string item =
              inner.substr(k, comma == std::string::npos ? std::string::npos : comma - k);
          if (!isDouble(item, x))
            fail(path, what + ": component " + std::to_string(component) + " '" + trim(item) +
                           "' is not a number");
          if (!std::isfinite(x))
            fail(path, "parameter '" + name + "' has a non-finite component " +
                           std::to_string(component) + " '" + trim(item) + "'");
          if (comma == std::string::npos) break;
          k = comma + 1, ++component;
        }
      }
    } else if (type != "string") {
      fail(path, "parameter '" + name + "' has type '" + type +
                     "', which Shrike does not use: valid types are double, int, bool, string, "
                     "Array(double), Array(string)");
    }
  }

  void list(const Teuchos::XMLObject& x, const std::string& path) const {
    std::set<std::string> names;
    for (int c = 0; c < x.numChildren(); ++c) {
      const Teuchos::XMLObject& e = x.getChild(c);
      const std::string& tag = e.getTag();
      // Teuchos writes these next to the parameters (e.g. in the resolved input).
      if (tag == "Validators" || tag == "Dependencies") continue;
      if (tag != "ParameterList" && tag != "Parameter")
        fail(path, "unexpected element <" + tag +
                       ">: a ParameterList holds only <Parameter> "
                       "and <ParameterList> elements");
      if (!e.hasAttribute("name"))
        fail(path, "a <" + tag + "> without a 'name' attribute (write <" + tag + " name=\"...\"" +
                       (tag == "Parameter" ? " type=\"...\" value=\"...\"/>)" : ">)"));
      const std::string& name = e.getAttribute("name");
      if (!names.insert(name).second)
        fail(path, "'" + name + "' is given twice: each name may appear once in a list");
      if (tag == "ParameterList") {
        list(e, path + "/" + name);
        continue;
      }
      if (!e.hasAttribute("type"))
        fail(path, "parameter '" + name +
                       "' has no 'type' attribute (valid types: double, int, "
                       "bool, string, Array(double), Array(string))");
      if (!e.hasAttribute("value")) fail(path, "parameter '" + name + "' has no 'value' attribute");
      value(path, name, e.getAttribute("type"), e.getAttribute("value"));
    }
  }
};
}  // namespace

std::shared_ptr<Teuchos::ParameterList> parseXml(const std::string& text, const std::string& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(file + ": the input file is empty (expected a <ParameterList>)");
  Teuchos::RCP<Teuchos::ParameterList> pl;
  Teuchos::XMLObject xml;
  try {
    xml = Teuchos::StringInputSource(text).getObject();
  } catch (const std::exception& e) {
    std::string what = e.what();
    while (!what.empty() && (what.back() == '\n' || what.back() == ' ')) what.pop_back();
    auto pos = what.rfind('\n');
    throw InputError(file + ": not a valid Teuchos XML parameter list: " +
                     (pos == std::string::npos ? what : what.substr(pos + 1)));
  }
  if (xml.isEmpty() || xml.getTag() != "ParameterList")
    throw InputError(file + ": not a valid Teuchos XML parameter list: the root element is <" +
                     (xml.isEmpty() ? std::string("?") : xml.getTag()) +
                     ">, expected <ParameterList name=\"Shrike\">");
  XmlScan{file}.list(xml, "Shrike");
  try {
    pl = Teuchos::getParametersFromXmlString(text);
  } catch (const std::exception& e) {
    // Teuchos' messages carry its source location on the first lines; keep the last, useful one.
    std::string what = e.what();
    while (!what.empty() && (what.back() == '\n' || what.back() == ' ')) what.pop_back();
    auto pos = what.rfind('\n');
    throw InputError(file + ": not a valid Teuchos XML parameter list: " +
                     (pos == std::string::npos ? what : what.substr(pos + 1)));
  }
  // Keep the RCP alive inside the shared_ptr's deleter.
  return std::shared_ptr<Teuchos::ParameterList>(pl.get(), [pl](Teuchos::ParameterList*) {});
}

std::string toXml(const Params& p) {
  std::ostringstream os;
  Teuchos::writeParameterListToXmlOStream(p.teuchos(), os);
  return os.str();
}

// ---------------------------------------------------------------------------- validation ---

namespace {

std::string typeOf(const Teuchos::ParameterEntry& e) {
  if (e.isList()) return "ParameterList";
  return e.getAny(false).typeName();
}

bool hasType(const Teuchos::ParameterEntry& e, ParamType t) {
  switch (t) {
    case ParamType::Double:
      return e.isType<double>();
    case ParamType::Integer:
      return e.isType<int>();
    case ParamType::Boolean:
      return e.isType<bool>();
    case ParamType::String:
      return e.isType<std::string>();
    case ParamType::Vec3:
      return e.isType<Teuchos::Array<double>>();
    case ParamType::StringArray:
      return e.isType<Teuchos::Array<std::string>>();
    case ParamType::RealArray:
      return e.isType<Teuchos::Array<double>>();
  }
  return false;
}

std::string valueText(const Teuchos::ParameterEntry& e) {
  std::ostringstream s;
  e.leftshift(s, false);
  std::string v = s.str();
  while (!v.empty() && (v.back() == '\n' || v.back() == ' ')) v.pop_back();
  return v;
}

void setDefault(Teuchos::ParameterList& valid, const Param& p) {
  switch (p.type) {
    case ParamType::Double:
      valid.set(p.name, p.realDefault, p.doc);
      break;
    case ParamType::Integer:
      valid.set(p.name, p.intDefault, p.doc);
      break;
    case ParamType::Boolean:
      valid.set(p.name, p.boolDefault, p.doc);
      break;
    case ParamType::String:
      valid.set(p.name, p.stringDefault, p.doc);
      break;
    case ParamType::Vec3:
      valid.set(p.name, Teuchos::Array<double>(p.vecDefault.begin(), p.vecDefault.end()), p.doc);
      break;
    case ParamType::StringArray:
      valid.set(p.name, Teuchos::Array<std::string>(p.arrayDefault.begin(), p.arrayDefault.end()),
                p.doc);
      break;
    case ParamType::RealArray:
      valid.set(p.name, Teuchos::Array<double>(p.realsDefault.begin(), p.realsDefault.end()),
                p.doc);
      break;
  }
}

struct Validator {
  std::string file;

  [[noreturn]] void fail(const std::string& path, const std::string& msg) const {
    throw InputError(file + ": " + path + ": " + msg);
  }

  void check(Teuchos::ParameterList& list, const Spec& spec, const std::string& path,
             const std::vector<const Param*>& extra = {}) const {
    std::vector<const Param*> params;
    for (const auto& p : spec.params()) params.push_back(&p);
    for (auto* p : extra) params.push_back(p);
    std::vector<std::string> validNames;
    for (auto* p : params) validNames.push_back(p->name);
    for (const auto& s : spec.sublists()) validNames.push_back(s.name);
    auto findParam = [&](const std::string& n) -> const Param* {
      for (auto* p : params)
        if (p->name == n) return p;
      return nullptr;
    };

    // 1. Every name in the input is known, and is a parameter or a sublist as declared.
    for (auto it = list.begin(); it != list.end(); ++it) {
      const std::string& n = list.name(it);
      const auto& e = list.entry(it);
      const Param* p = findParam(n);
      const SublistSpec* s = spec.findSublist(n);
      if (!p && !s && !(e.isList() && spec.anySublist())) {
        std::string msg =
            "unknown " + std::string(e.isList() ? "sublist" : "parameter") + " '" + n + "'.";
        const std::string close = closestMatch(n, validNames);
        if (!close.empty()) msg += " Did you mean '" + close + "'?";
        msg += " Valid names here: " +
               (validNames.empty() ? std::string("(none)") : joinQuoted(validNames)) + ".";
        fail(path, msg);
      }
      if (p && e.isList())
        fail(path, "'" + n + "' must be a parameter of type " + teuchosTypeName(p->type) +
                       ", not a ParameterList");
      if (s && !e.isList()) fail(path, "'" + n + "' must be a ParameterList, not a parameter");
    }

    // 2. Types (an int where a double is expected is promoted), required parameters.
    for (auto* p : params) {
      if (!list.isParameter(p->name)) {
        if (p->required)
          fail(path, "missing required parameter '" + p->name + "' (" + teuchosTypeName(p->type) +
                         (p->unit.empty() ? "" : ", " + p->unit) + "): " + p->doc);
        continue;
      }
      auto& e = list.getEntry(p->name);
      if (p->type == ParamType::Double && e.isType<int>())
        list.set(p->name, double(list.get<int>(p->name)));
      if (!hasType(list.getEntry(p->name), p->type))
        fail(path, "parameter '" + p->name + "' has type " + typeOf(e) + " (value " + valueText(e) +
                       "), expected type=\"" + teuchosTypeName(p->type) + "\"");
    }

    // 3. Teuchos fills in the defaults (this level only; sublists are recursed below).
    Teuchos::ParameterList valid(path);
    for (auto* p : params) setDefault(valid, *p);
    for (auto it = list.begin(); it != list.end(); ++it)
      if (list.entry(it).isList()) valid.sublist(list.name(it));
    list.validateParametersAndSetDefaults(valid, 0);

    // 4. Values: ranges, choices, vector sizes.
    for (auto* p : params) {
      if (p->type == ParamType::Double || p->type == ParamType::Integer) {
        const double v = p->type == ParamType::Double ? list.get<double>(p->name)
                                                      : double(list.get<int>(p->name));
        const bool belowLo = p->loOpen ? !(v > p->lo) : !(v >= p->lo);
        const bool aboveHi = p->hiOpen ? !(v < p->hi) : !(v <= p->hi);
        if (std::isnan(v) || belowLo || aboveHi)
          fail(path, "parameter '" + p->name + "' = " + number(v) +
                         (p->unit.empty() ? "" : " " + p->unit) + " is out of range: allowed " +
                         p->rangeText());
      }
      if (p->type == ParamType::Vec3) {
        const auto& a = list.get<Teuchos::Array<double>>(p->name);
        if (a.size() != 3)
          fail(path, "parameter '" + p->name + "' must have 3 components, it has " +
                         std::to_string(a.size()));
        for (double v : a)
          if (!std::isfinite(v))
            fail(path, "parameter '" + p->name + "' has a non-finite component");
      }
      if (p->type == ParamType::RealArray) {
        const auto& a = list.get<Teuchos::Array<double>>(p->name);
        for (int k = 0; k < int(a.size()); ++k) {
          const double v = a[k];
          const bool belowLo = p->loOpen ? !(v > p->lo) : !(v >= p->lo);
          const bool aboveHi = p->hiOpen ? !(v < p->hi) : !(v <= p->hi);
          if (!std::isfinite(v) || belowLo || aboveHi)
            fail(path, "parameter '" + p->name + "': component " + std::to_string(k + 1) + " = " +
                           number(v) + (p->unit.empty() ? "" : " " + p->unit) +
                           " is out of range: allowed " + p->rangeText());
        }
      }
      if (p->type == ParamType::String && !p->choices.empty()) {
        const std::string v = list.get<std::string>(p->name);
        bool ok = false;
        for (const auto& c : p->choices) ok = ok || c == v;
        if (!ok) {
          std::string msg = "parameter '" + p->name + "' = '" + v + "' is not a valid choice.";
          const std::string close = closestMatch(v, p->choices);
          if (!close.empty()) msg += " Did you mean '" + close + "'?";
          fail(path, msg + " Valid choices: " + joinQuoted(p->choices) + ".");
        }
      }
    }

    // 5. Sublists.
    for (const auto& s : spec.sublists()) {
      if (!list.isSublist(s.name)) {
        if (s.required) fail(path, "missing required sublist '" + s.name + "': " + s.doc);
        if (s.kind == SublistKind::Component) continue;  // optional component: absent means none
        list.sublist(s.name);  // fixed and instance lists default to empty
      }
      checkSublist(list.sublist(s.name), s, path + "/" + s.name);
    }
    if (auto* any = spec.anySublist())
      for (auto it = list.begin(); it != list.end(); ++it) {
        const std::string n = list.name(it);
        if (list.entry(it).isList() && !spec.findSublist(n))
          check(list.sublist(n), *any->spec, path + "/" + n);
      }
  }

  void checkSublist(Teuchos::ParameterList& l, const SublistSpec& s,
                    const std::string& path) const {
    switch (s.kind) {
      case SublistKind::Fixed:
        check(l, *s.spec, path);
        break;
      case SublistKind::Component:
        checkComponent(l, s.componentKind, path);
        break;
      case SublistKind::Instances:
        for (auto it = l.begin(); it != l.end(); ++it) {
          const std::string n = l.name(it);
          if (!l.entry(it).isList())
            fail(path, "'" + n + "' must be a ParameterList naming one " + s.componentKind +
                           " (each entry of '" + s.name + "' is a named sublist with a Type)");
          checkComponent(l.sublist(n), s.componentKind, path + "/" + n);
        }
        break;
    }
  }

  void checkComponent(Teuchos::ParameterList& l, const std::string& kind,
                      const std::string& path) const {
    const auto valid = Registry::instance().names(kind);
    if (!l.isParameter("Type") || !l.isType<std::string>("Type"))
      fail(path, "missing parameter 'Type' (string) selecting the " + kind +
                     ". Valid types: " + joinQuoted(valid) + ".");
    const auto& info =
        Registry::instance().lookup(kind, l.get<std::string>("Type"), file + ": " + path);
    static const Param typeParam = [] {
      Param p;
      p.name = "Type", p.type = ParamType::String, p.required = true;
      p.doc = "the registered component to use";
      return p;
    }();
    check(l, info.spec(), path, {&typeParam});
  }
};

}  // namespace

Params validate(std::shared_ptr<Teuchos::ParameterList> list, const Spec& spec,
                const std::string& file) {
  // Teuchos' XML reader drops the root list's name and calls it "ANONYMOUS": the root of an
  // input is "Shrike" (the paths in messages, and the name in the resolved XML).
  const std::string root =
      list->name().empty() || list->name() == "ANONYMOUS" ? "Shrike" : list->name();
  list->setName(root);
  Validator{file}.check(*list, spec, root);
  const Teuchos::ParameterList* raw = list.get();
  return Params(std::move(list), raw, root, file);
}

}  // namespace shrike
