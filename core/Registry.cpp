#include "core/Registry.hpp"

#include <stdexcept>

#include "core/Error.hpp"

namespace shrike {

Registry& Registry::instance() {
  static Registry r;
  return r;
}

void Registry::add(ComponentInfo info) {
  auto& kind = byKind_[info.kind];
  if (kind.count(info.name))
    throw std::logic_error("component '" + info.name + "' of kind '" + info.kind +
                           "' registered twice");
  kind[info.name] = std::move(info);
}

const ComponentInfo* Registry::find(const std::string& kind, const std::string& name) const {
  auto k = byKind_.find(kind);
  if (k == byKind_.end()) return nullptr;
  auto c = k->second.find(name);
  return c == k->second.end() ? nullptr : &c->second;
}

const ComponentInfo& Registry::lookup(const std::string& kind, const std::string& name,
                                      const std::string& where) const {
  if (auto* c = find(kind, name)) return *c;
  const auto valid = names(kind);
  std::string msg = where + ": unknown " + kind + " Type '" + name + "'.";
  const std::string close = closestMatch(name, valid);
  if (!close.empty()) msg += " Did you mean '" + close + "'?";
  msg += " Valid " + kind +
         " types: " + (valid.empty() ? std::string("(none)") : joinQuoted(valid)) + ".";
  throw InputError(msg);
}

std::vector<std::string> Registry::names(const std::string& kind) const {
  std::vector<std::string> out;
  auto k = byKind_.find(kind);
  if (k != byKind_.end())
    for (const auto& [n, c] : k->second) out.push_back(n);
  return out;
}

std::vector<std::string> Registry::kinds() const {
  std::vector<std::string> out;
  for (const auto& [k, m] : byKind_) out.push_back(k);
  return out;
}

}  // namespace shrike
