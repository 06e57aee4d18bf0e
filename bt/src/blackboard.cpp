#include "dmsnav/bt/blackboard.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace dmsnav::bt {

namespace detail {

bool anyAsNumber(const std::any& value, long double& out, bool& is_integral) {
  is_integral = true;
  if (const auto* v = std::any_cast<int>(&value)) return out = *v, true;
  if (const auto* v = std::any_cast<long>(&value)) return out = static_cast<long double>(*v), true;
  if (const auto* v = std::any_cast<long long>(&value)) {
    return out = static_cast<long double>(*v), true;
  }
  if (const auto* v = std::any_cast<unsigned>(&value)) return out = *v, true;
  if (const auto* v = std::any_cast<unsigned long>(&value)) {
    return out = static_cast<long double>(*v), true;
  }
  if (const auto* v = std::any_cast<unsigned long long>(&value)) {
    return out = static_cast<long double>(*v), true;
  }
  if (const auto* v = std::any_cast<short>(&value)) return out = *v, true;
  if (const auto* v = std::any_cast<unsigned short>(&value)) return out = *v, true;
  if (const auto* v = std::any_cast<signed char>(&value)) return out = *v, true;
  if (const auto* v = std::any_cast<unsigned char>(&value)) return out = *v, true;
  if (const auto* v = std::any_cast<bool>(&value)) return out = *v ? 1 : 0, true;
  is_integral = false;
  if (const auto* v = std::any_cast<double>(&value)) {
    out = *v;
    is_integral = std::floor(*v) == *v;
    return true;
  }
  if (const auto* v = std::any_cast<float>(&value)) {
    out = *v;
    is_integral = std::floor(*v) == *v;
    return true;
  }
  return false;
}

std::string anyTypeName(const std::any& value) {
  if (!value.has_value()) return "empty";
  return demangle(value.type().name());
}

}  // namespace detail

namespace {
bool isPrivateKey(std::string_view key) { return !key.empty() && key.front() == '_'; }
}  // namespace

Blackboard* Blackboard::resolveMutable(const std::string& key, std::string& local_key) {
  // Mirrors BT.CPP's createEntryImpl: an entry that does not exist yet is created where the
  // key is remapped to, else here.
  if (!key.empty() && key.front() == '@') return root().resolveMutable(key.substr(1), local_key);
  if (storage_.count(key) != 0 || parent_ == nullptr) {
    local_key = key;
    return this;
  }
  auto it = remapping_.find(key);
  if (it != remapping_.end()) return parent_->resolveMutable(it->second, local_key);
  if (autoremap_ && !isPrivateKey(key)) return parent_->resolveMutable(key, local_key);
  local_key = key;
  return this;
}

const Blackboard::Entry* Blackboard::getEntry(std::string_view key) const {
  // Walks up without copying the key (this is on every getInput); only "@" allocates.
  if (!key.empty() && key.front() == '@') return root().getEntry(key.substr(1));
  auto it = storage_.find(key);
  if (it != storage_.end()) return &it->second;
  if (parent_ == nullptr) return nullptr;
  auto remap = remapping_.find(key);
  if (remap != remapping_.end()) return parent_->getEntry(remap->second);
  if (autoremap_ && !isPrivateKey(key)) return parent_->getEntry(key);
  return nullptr;
}

Blackboard::Entry* Blackboard::getEntry(std::string_view key) {
  return const_cast<Entry*>(static_cast<const Blackboard*>(this)->getEntry(key));
}

Blackboard::Entry& Blackboard::entryForWrite(const std::string& key) {
  std::string local;
  Blackboard* owner = resolveMutable(key, local);
  return owner->storage_[local];
}

Blackboard::Entry& Blackboard::createEntry(const std::string& key, const PortInfo& info) {
  Entry& entry = entryForWrite(key);
  const std::type_index untyped(typeid(void));
  const std::type_index text(typeid(std::string));
  if (info.type == untyped) return entry;
  if (entry.type == untyped) {
    entry.type = info.type;
    entry.type_name = info.type_name;
    entry.converter = info.converter;
    // A string stored before the type was known is converted now, so reads see the type.
    if (const auto* s = std::any_cast<std::string>(&entry.value); s && info.type != text) {
      if (entry.converter) entry.value = entry.converter(*s);
    }
    return entry;
  }
  // BT.CPP allows a std::string entry to feed a typed port (convertFromString on read).
  if (entry.type != info.type && entry.type != text && info.type != text) {
    throw std::logic_error("blackboard entry [" + key + "] was created with type " +
                           entry.type_name + " and is used as " + info.type_name + " elsewhere");
  }
  return entry;
}

void Blackboard::setAny(const std::string& key, std::any value) {
  Entry& entry = entryForWrite(key);
  const std::type_index untyped(typeid(void));
  if (entry.type != untyped && value.type() != entry.type) {
    if (const auto* s = std::any_cast<std::string>(&value); s && entry.converter) {
      entry.value = entry.converter(*s);
      stamp(entry);
      return;
    }
    throw std::logic_error("Blackboard: entry [" + key + "] holds " + entry.type_name +
                           ", cannot store " + detail::anyTypeName(value));
  }
  entry.value = std::move(value);
  stamp(entry);
}

void Blackboard::unset(const std::string& key) {
  std::string local;
  Blackboard* owner = resolveMutable(key, local);
  owner->storage_.erase(local);
}

void Blackboard::addSubtreeRemapping(std::string internal, std::string external) {
  remapping_[std::move(internal)] = std::move(external);
}

std::vector<std::string> Blackboard::localKeys() const {
  std::vector<std::string> keys;
  keys.reserve(storage_.size());
  for (const auto& [key, entry] : storage_) keys.push_back(key);
  return keys;
}

Blackboard& Blackboard::root() {
  Blackboard* bb = this;
  while (bb->parent_ != nullptr) bb = bb->parent_;
  return *bb;
}

const Blackboard& Blackboard::root() const {
  const Blackboard* bb = this;
  while (bb->parent_ != nullptr) bb = bb->parent_;
  return *bb;
}

void Blackboard::stamp(Entry& entry) const {
  ++entry.sequence_id;
  entry.stamp = (clock_ != nullptr && *clock_) ? (*clock_)() : Time{};
}

}  // namespace dmsnav::bt
