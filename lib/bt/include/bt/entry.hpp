#pragma once
// One typed value: a blackboard entry or a port literal. Typed storage, so reading and writing a
// double or an Eigen vector in a tick never allocates.
#include <cmath>
#include <cstdint>
#include <limits>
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
  void markWritten() noexcept {
    written_ = true;
    ++version_;
  }
  /// UnsetBlackboard: the entry keeps its type and address (nodes hold it), but reads fail until written.
  void markUnwritten() noexcept { written_ = false; }
  /// Counts the writes (SkipUnlessUpdated, WaitValueUpdate): 0 = never written.
  std::uint64_t version() const noexcept { return version_; }

  /// The value as a number, for scripts and Switch: arithmetic types, bools (0/1) and enums.
  virtual bool toNumber(double& out) const = 0;
  /// Stores a number; false if the type is not numeric or `v` does not fit (an int that is not integral).
  virtual bool fromNumber(double v) = 0;
  /// The value if the entry holds a std::string, else nullptr.
  virtual const std::string* asString() const = 0;
  /// Copies `other` of the same type; false for another type.
  virtual bool assign(const Entry& other) = 0;

  /// Parses `text` into the value (and marks it written); false if the type has no such literal.
  virtual bool assignFromText(std::string_view text) = 0;
  virtual std::string toText() const = 0;
  virtual std::unique_ptr<Entry> clone() const = 0;

 private:
  const std::type_info* type_;
  std::string type_name_;
  bool written_ = false;
  std::uint64_t version_ = 0;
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
  bool toNumber(double& out) const override {
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
      out = static_cast<double>(value);
      return true;
    } else {
      (void)out;
      return false;
    }
  }
  bool fromNumber(double v) override {
    if constexpr (std::is_same_v<T, bool>) {
      value = v != 0.0;
    } else if constexpr (std::is_floating_point_v<T>) {
      value = static_cast<T>(v);
    } else if constexpr (std::is_integral_v<T> || std::is_enum_v<T>) {
      using I = std::conditional_t<std::is_enum_v<T>, std::underlying_type<T>, std::common_type<T>>;
      using U = typename I::type;
      if (!(v == std::floor(v)) || v < static_cast<double>(std::numeric_limits<U>::lowest()) ||
          v > static_cast<double>(std::numeric_limits<U>::max()))
        return false;
      value = static_cast<T>(static_cast<U>(v));
    } else {
      (void)v;
      return false;
    }
    markWritten();
    return true;
  }
  const std::string* asString() const override {
    if constexpr (std::is_same_v<T, std::string>) return &value;
    else return nullptr;
  }
  bool assign(const Entry& other) override {
    if (other.type() != typeid(T)) return false;
    value = static_cast<const TypedEntry<T>&>(other).value;
    markWritten();
    return true;
  }

  T value{};
};

}  // namespace bt
