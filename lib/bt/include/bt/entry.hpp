#pragma once
// One typed value: a blackboard entry or a port literal. Typed storage, so reading and writing a
// double or an Eigen vector in a tick never allocates.
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>

#include "bt/convert.hpp"

namespace bt {

/// The type an assigned value is stored as: Eigen expressions become their plain matrix type and
/// C strings become std::string, so `setOutput("p", 0.5 * v)` and `set("s", "text")` do what they say.
template <class V, class = void>
struct StoredType {
  using type = V;
};
template <class V>
struct StoredType<V, std::enable_if_t<std::is_base_of_v<Eigen::EigenBase<V>, V>>> {
  using type = typename V::PlainObject;
};
template <std::size_t N>
struct StoredType<char[N]> {
  using type = std::string;
};
template <>
struct StoredType<const char*> {
  using type = std::string;
};
template <class V>
using StoredType_t = typename StoredType<V>::type;

class Entry {
 public:
  Entry(const std::type_info& type, std::string type_name) : type_(&type), type_name_(std::move(type_name)) {}
  virtual ~Entry() = default;
  Entry(const Entry&) = default;
  Entry& operator=(const Entry&) = delete;

  const std::type_info& type() const noexcept { return *type_; }
  const std::string& typeName() const noexcept { return type_name_; }
  bool written() const noexcept { return written_; }
  void markWritten() noexcept { written_ = true; }

  /// Parses `text` into the value (and marks it written); false if the type has no such literal.
  virtual bool assignFromText(std::string_view text) = 0;
  virtual std::string toText() const = 0;
  virtual std::unique_ptr<Entry> clone() const = 0;

 private:
  const std::type_info* type_;
  std::string type_name_;
  bool written_ = false;
};

template <class T>
class TypedEntry final : public Entry {
 public:
  TypedEntry() : Entry(typeid(T), Convert<T>::name()) {}
  explicit TypedEntry(const T& v) : Entry(typeid(T), Convert<T>::name()), value(v) { markWritten(); }

  bool assignFromText(std::string_view text) override {
    if (!Convert<T>::parse(text, value)) return false;
    markWritten();
    return true;
  }
  std::string toText() const override { return written() ? Convert<T>::print(value) : "<unset>"; }
  std::unique_ptr<Entry> clone() const override { return std::make_unique<TypedEntry<T>>(*this); }

  T value{};
};

}  // namespace bt
