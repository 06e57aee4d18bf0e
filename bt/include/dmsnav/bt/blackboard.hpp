#pragma once
/// The blackboard: typed entries shared by the nodes of one tree or subtree (BT.CPP 4.x).
///
/// Each SubTree gets its own blackboard whose parent is the caller's. A key is looked up here
/// first, then through the explicit remapping (port `internal="{external}"`), then, with
/// `_autoremap`, under the same name in the parent, except keys that start with `_`, which
/// stay private. `@key` always means the root blackboard's `key`.

#include <any>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <typeindex>
#include <vector>

#include "dmsnav/bt/expected.hpp"
#include "dmsnav/bt/ports.hpp"
#include "dmsnav/core/time.hpp"

namespace dmsnav::bt {

/// Reads a std::any as T: the exact type, a string parsed with convertFromString<T>, or a
/// number converted to another arithmetic type without loss (BT.CPP's Any::cast).
template <typename T>
Expected<T> anyCast(const std::any& value);

class Blackboard {
 public:
  struct Entry {
    std::any value{};
    /// typeid(void): not yet typed, any value may be stored.
    std::type_index type{typeid(void)};
    std::string type_name{};
    /// Parses strings stored into a typed entry (from SetBlackboard or scripts).
    StringToAny converter{};
    /// Incremented by every write (WasEntryUpdated, BT.CPP's sequence_id).
    uint64_t sequence_id{0};
    /// Tick-clock time of the last write.
    Time stamp{};
  };

  /// A root blackboard when parent is null. The parent must outlive this one.
  explicit Blackboard(Blackboard* parent = nullptr) : parent_(parent) {}
  Blackboard(const Blackboard&) = delete;
  Blackboard& operator=(const Blackboard&) = delete;

  /// Stores value under key, creating the entry here (or where the key is remapped to).
  /// Throws std::logic_error when the entry is typed with another type.
  template <typename T>
  void set(const std::string& key, T value);

  /// Reads key as T; an error text when missing, empty or not convertible.
  template <typename T>
  Expected<T> get(const std::string& key) const;

  /// The entry key resolves to, or null.
  const Entry* getEntry(std::string_view key) const;
  Entry* getEntry(std::string_view key);
  /// Finds or creates the entry for key, typed by `info` when it is not yet typed. Throws
  /// std::logic_error when the entry already has a different type.
  Entry& createEntry(const std::string& key, const PortInfo& info);
  /// Stores a value of any type (used by scripts and SetBlackboard): strings are converted to
  /// a typed entry's type.
  void setAny(const std::string& key, std::any value);
  /// Removes the entry (here or where the key is remapped); no effect when absent.
  void unset(const std::string& key);

  /// `internal` in this blackboard means `external` in the parent.
  void addSubtreeRemapping(std::string internal, std::string external);
  void enableAutoRemapping(bool enabled) { autoremap_ = enabled; }

  /// Keys stored locally (not remapped), sorted.
  std::vector<std::string> localKeys() const;
  Blackboard* parent() const { return parent_; }
  Blackboard& root();
  const Blackboard& root() const;

  /// Time used to stamp writes; null means Time{} (set by the Tree).
  void setClock(const std::function<Time()>* clock) { clock_ = clock; }

 private:
  Blackboard* resolveMutable(const std::string& key, std::string& local_key);
  void stamp(Entry& entry) const;
  Entry& entryForWrite(const std::string& key);

  Blackboard* parent_;
  std::map<std::string, Entry, std::less<>> storage_{};
  std::map<std::string, std::string, std::less<>> remapping_{};
  bool autoremap_{false};
  const std::function<Time()>* clock_{nullptr};
};

// ---- implementation ----

namespace detail {
/// The value as long double when it holds a built-in arithmetic type.
bool anyAsNumber(const std::any& value, long double& out, bool& is_integral);
std::string anyTypeName(const std::any& value);
}  // namespace detail

template <typename T>
Expected<T> anyCast(const std::any& value) {
  if (!value.has_value()) return Unexpected("the entry is empty");
  if (const T* exact = std::any_cast<T>(&value)) return *exact;
  if constexpr (!std::is_same_v<T, std::string>) {
    if (const auto* text = std::any_cast<std::string>(&value)) {
      try {
        return convertFromString<T>(*text);
      } catch (const std::exception& e) {
        return Unexpected(e.what());
      }
    }
  }
  long double number = 0;
  bool integral = false;
  if (detail::anyAsNumber(value, number, integral)) {
    if constexpr (std::is_same_v<T, bool>) {
      if (number == 0 || number == 1) return number == 1;
    } else if constexpr (std::is_enum_v<T>) {
      if (integral) return static_cast<T>(static_cast<long long>(number));
    } else if constexpr (std::is_integral_v<T>) {
      if (number == static_cast<long double>(static_cast<long long>(number)) &&
          number >= static_cast<long double>(std::numeric_limits<T>::lowest()) &&
          number <= static_cast<long double>(std::numeric_limits<T>::max())) {
        return static_cast<T>(number);
      }
    } else if constexpr (std::is_floating_point_v<T>) {
      return static_cast<T>(number);
    } else if constexpr (std::is_same_v<T, std::string>) {
      return integral ? convertToString(static_cast<long long>(number))
                      : convertToString(static_cast<double>(number));
    }
  }
  return Unexpected("cannot read a value of type " + detail::anyTypeName(value) + " as " +
                    typeName<T>());
}

template <typename T>
void Blackboard::set(const std::string& key, T value) {
  Entry& entry = entryForWrite(key);
  if (entry.type == std::type_index(typeid(void))) {
    if constexpr (!std::is_same_v<T, std::string>) {
      entry.type = std::type_index(typeid(T));
      entry.type_name = typeName<T>();
      entry.converter = &detail::convertToAny<T>;
    }
  } else if (entry.type != std::type_index(typeid(T))) {
    if constexpr (std::is_same_v<T, std::string>) {
      if (entry.converter) {
        entry.value = entry.converter(value);
        stamp(entry);
        return;
      }
    }
    throw std::logic_error("Blackboard::set(" + key + "): the entry holds " + entry.type_name +
                           ", cannot store " + typeName<T>());
  }
  entry.value = std::any(std::move(value));
  stamp(entry);
}

template <typename T>
Expected<T> Blackboard::get(const std::string& key) const {
  const Entry* entry = getEntry(key);
  if (entry == nullptr) return Unexpected("no blackboard entry [" + key + "]");
  auto result = anyCast<T>(entry->value);
  if (!result) return Unexpected("blackboard entry [" + key + "]: " + result.error());
  return result;
}

}  // namespace dmsnav::bt
