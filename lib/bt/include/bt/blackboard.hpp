#pragma once
// Typed key/value store shared by the nodes of one tree (and, through remapping, by its subtrees).
// Entries are created with a fixed type, either when a tree is built (a port refers to {key}) or by
// the first set<T>(); afterwards a different type is an error. Entry addresses are stable, so nodes
// bind them once at creation and read them in ticks without lookups.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bt/entry.hpp"
#include "bt/status.hpp"

namespace bt {

class Blackboard {
 public:
  /// `root` is the tree's top blackboard, used for "@key" references; nullptr means this is the root.
  explicit Blackboard(Blackboard* root = nullptr) : root_(root) {}
  Blackboard(const Blackboard&) = delete;
  Blackboard& operator=(const Blackboard&) = delete;

  /// Writes `value`, creating the entry if needed. Throws LogicError if the entry has another type.
  template <class V>
  void set(const std::string& key, const V& value) {
    using T = StoredType_t<V>;
    Entry& e = getOrCreate(key, [] { return std::make_unique<TypedEntry<T>>(); });
    typed<T>(e, key).value = value;
    e.markWritten();
  }

  /// The value of a written entry. Throws LogicError if it is missing, unwritten or of another type.
  template <class T>
  const T& get(const std::string& key) const {
    const Entry* e = find(key);
    if (e == nullptr) throw LogicError("blackboard: no entry '" + key + "'");
    if (!e->written()) throw LogicError("blackboard: entry '" + key + "' read before it was written");
    return typed<T>(*e, key).value;
  }

  /// The entry for `key` after remapping, or nullptr.
  const Entry* find(const std::string& key) const;
  Entry* find(const std::string& key);
  bool has(const std::string& key) const { return find(key) != nullptr; }

  /// The entry for `key` after remapping; created by `make` where the remapping ends if absent.
  Entry& getOrCreate(const std::string& key, const std::function<std::unique_ptr<Entry>()>& make);

  /// SubTree port remapping: `key` of this blackboard is `parent_key` of `parent`.
  void remap(const std::string& key, Blackboard& parent, const std::string& parent_key);
  /// SubTree `_autoremap`: keys not found here resolve to the same key of `parent`.
  void autoremap(Blackboard& parent) { autoremap_parent_ = &parent; }
  /// SubTree literal port (`port="0.5"`): the entry takes the type of the first port that binds it.
  void setPendingLiteral(const std::string& key, std::string text) { pending_literals_[key] = std::move(text); }
  /// The literal given for `key` by the SubTree, or nullptr.
  const std::string* pendingLiteral(const std::string& key) const;

  /// Keys of the entries stored in this blackboard (not the remapped ones), sorted.
  std::vector<std::string> keys() const;

 private:
  template <class T>
  static TypedEntry<T>& typed(Entry& e, const std::string& key) {
    if (e.type() != typeid(T))
      throw LogicError("blackboard: entry '" + key + "' holds " + e.typeName() + ", not " + Convert<T>::name());
    return static_cast<TypedEntry<T>&>(e);
  }
  template <class T>
  static const TypedEntry<T>& typed(const Entry& e, const std::string& key) {
    return typed<T>(const_cast<Entry&>(e), key);
  }
  /// Follows remaps: the blackboard and key where the entry for `key` lives (or would live).
  std::pair<Blackboard*, std::string> owner(const std::string& key);

  Blackboard* root_;
  std::map<std::string, std::unique_ptr<Entry>, std::less<>> entries_;
  std::map<std::string, std::pair<Blackboard*, std::string>, std::less<>> remaps_;
  std::map<std::string, std::string, std::less<>> pending_literals_;
  Blackboard* autoremap_parent_ = nullptr;
};

}  // namespace bt
