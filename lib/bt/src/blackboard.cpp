#include "bt/blackboard.hpp"

#include <set>

namespace bt {

std::pair<Blackboard*, std::string> Blackboard::owner(const std::string& key) {
  if (!key.empty() && key.front() == '@') {
    Blackboard* top = root_ != nullptr ? root_ : this;
    return {top, key.substr(1)};
  }
  Blackboard* bb = this;
  std::string k = key;
  std::set<const Blackboard*> visited;  // remaps form a chain up the subtree nesting; guard anyway
  while (visited.insert(bb).second) {
    if (bb->entries_.count(k) != 0) return {bb, k};
    if (const auto it = bb->remaps_.find(k); it != bb->remaps_.end()) {
      const auto next = it->second;
      bb = next.first;
      k = next.second;
      if (!k.empty() && k.front() == '@') return bb->owner(k);
      continue;
    }
    if (bb->pending_literals_.count(k) != 0) return {bb, k};
    if (bb->autoremap_parent_ != nullptr) {
      bb = bb->autoremap_parent_;
      continue;
    }
    return {bb, k};
  }
  throw LogicError("blackboard: remapping of '" + key + "' loops");
}

Entry* Blackboard::find(const std::string& key) {
  auto [bb, k] = owner(key);
  const auto it = bb->entries_.find(k);
  return it == bb->entries_.end() ? nullptr : it->second.get();
}

const Entry* Blackboard::find(const std::string& key) const { return const_cast<Blackboard*>(this)->find(key); }

Entry& Blackboard::getOrCreate(const std::string& key, const std::function<std::unique_ptr<Entry>()>& make) {
  auto [bb, k] = owner(key);
  auto& slot = bb->entries_[k];
  if (!slot) {
    auto fresh = make();
    if (const std::string* text = bb->pendingLiteral(k); text != nullptr && !fresh->assignFromText(*text))
      throw LogicError("the SubTree gives '" + k + "' the value '" + *text + "', which is not a " + fresh->typeName());
    slot = std::move(fresh);
  }
  return *slot;
}

void Blackboard::remap(const std::string& key, Blackboard& parent, const std::string& parent_key) {
  remaps_[key] = {&parent, parent_key};
}

const std::string* Blackboard::pendingLiteral(const std::string& key) const {
  const auto it = pending_literals_.find(key);
  return it == pending_literals_.end() ? nullptr : &it->second;
}

std::vector<std::string> Blackboard::keys() const {
  std::vector<std::string> out;
  for (const auto& [k, e] : entries_) out.push_back(k);
  return out;
}

}  // namespace bt
