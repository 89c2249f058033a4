// The component registry: every physics term, material, EOS, part type, boundary condition,
// contact algorithm and output registers here under the name users write in XML, with its doc
// string and its Spec. A component registers itself in its own .cpp file:
//
//   SHRIKE_REGISTER(Eos, MieGruneisen, "Mie-Gruneisen", "Shock Hugoniot EOS ...");
//
// where the class has `static Spec spec()` and a constructor taking `const Params&`, and the
// base class names its kind: `static constexpr const char* kKind = "EOS";`.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/Parameters.hpp"

namespace shrike {

struct ComponentInfo {
  std::string kind;  // "EOS", "Material", "Part", ...
  std::string name;  // the XML Type value
  std::string doc;
  std::function<Spec()> spec;
};

class Registry {
 public:
  static Registry& instance();

  void add(ComponentInfo info);  // a duplicate name within a kind is a program error
  const ComponentInfo* find(const std::string& kind, const std::string& name) const;
  // The component for `name`, or an InputError at `where` listing the registered names.
  const ComponentInfo& lookup(const std::string& kind, const std::string& name,
                              const std::string& where) const;
  std::vector<std::string> names(const std::string& kind) const;
  std::vector<std::string> kinds() const;

 private:
  std::map<std::string, std::map<std::string, ComponentInfo>> byKind_;
};

// A typed factory over one base class.
template <class Base>
class Factory {
 public:
  using Make = std::function<std::unique_ptr<Base>(const Params&)>;

  static bool add(const std::string& name, const std::string& doc, std::function<Spec()> spec,
                  Make make) {
    Registry::instance().add({Base::kKind, name, doc, std::move(spec)});
    makers()[name] = std::move(make);
    return true;
  }

  // `p` is a validated component sublist; its "Type" selects the component.
  static std::unique_ptr<Base> create(const Params& p) {
    const std::string type = p.string("Type");
    Registry::instance().lookup(Base::kKind, type, p.path());
    return makers().at(type)(p);
  }

 private:
  static std::map<std::string, Make>& makers() {
    static std::map<std::string, Make> m;
    return m;
  }
};

#define SHRIKE_CAT_(a, b) a##b
#define SHRIKE_CAT(a, b) SHRIKE_CAT_(a, b)
#define SHRIKE_REGISTER(Base, Class, Name, Doc)                                       \
  namespace {                                                                         \
  const bool SHRIKE_CAT(shrike_registered_, __LINE__) = ::shrike::Factory<Base>::add( \
      Name, Doc, &Class::spec,                                                        \
      [](const ::shrike::Params& p) { return std::unique_ptr<Base>(new Class(p)); }); \
  }

}  // namespace shrike
