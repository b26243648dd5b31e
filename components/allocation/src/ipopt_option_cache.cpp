// The option table in front of Ipopt's options list (see ipopt_option_cache.hpp).
#include "vtol/allocation/ipopt_option_cache.hpp"

namespace vtol::allocation {

template <typename T, typename Read>
bool IpoptOptionCache::answer(Table<T>& table, const std::string& tag, const std::string& prefix, T& value,
                              Read read) {
  std::vector<Answer<T>>& answers = table[tag];
  for (const Answer<T>& a : answers) {
    if (a.prefix == prefix) {
      value = a.value;
      return a.found;
    }
  }
  // First read: the list decides (and throws for an unknown option, which is not stored).
  const bool found = read(value);
  answers.push_back({prefix, found, value});
  return found;
}

bool IpoptOptionCache::GetStringValue(const std::string& tag, std::string& value, const std::string& prefix) const {
  return answer(strings_, tag, prefix, value, [&](std::string& v) { return OptionsList::GetStringValue(tag, v, prefix); });
}

bool IpoptOptionCache::GetEnumValue(const std::string& tag, Ipopt::Index& value, const std::string& prefix) const {
  return answer(enums_, tag, prefix, value, [&](Ipopt::Index& v) { return OptionsList::GetEnumValue(tag, v, prefix); });
}

bool IpoptOptionCache::GetBoolValue(const std::string& tag, bool& value, const std::string& prefix) const {
  return answer(bools_, tag, prefix, value, [&](bool& v) { return OptionsList::GetBoolValue(tag, v, prefix); });
}

bool IpoptOptionCache::GetNumericValue(const std::string& tag, Ipopt::Number& value, const std::string& prefix) const {
  return answer(numbers_, tag, prefix, value,
                [&](Ipopt::Number& v) { return OptionsList::GetNumericValue(tag, v, prefix); });
}

bool IpoptOptionCache::GetIntegerValue(const std::string& tag, Ipopt::Index& value, const std::string& prefix) const {
  return answer(integers_, tag, prefix, value,
                [&](Ipopt::Index& v) { return OptionsList::GetIntegerValue(tag, v, prefix); });
}

void IpoptOptionCache::forget() {
  strings_.clear();
  enums_.clear();
  bools_.clear();
  numbers_.clear();
  integers_.clear();
}

void IpoptOptionCache::forget(const std::string& tag) {
  // The list finds a read under prefix + name or under the name alone: a set of
  // "resto.mu_init" or "mu_init" reaches every read of "mu_init". (Ipopt refuses any
  // spelling of a name but the registered one, in sets and reads alike.)
  const std::size_t dot = tag.rfind('.');
  const std::string name = dot == std::string::npos ? tag : tag.substr(dot + 1);
  strings_.erase(name);
  enums_.erase(name);
  bools_.erase(name);
  numbers_.erase(name);
  integers_.erase(name);
}

void IpoptOptionCache::operator=(const OptionsList& source) {
  forget();
  OptionsList::operator=(source);
}

void IpoptOptionCache::clear() {
  forget();
  OptionsList::clear();
}

void IpoptOptionCache::SetRegisteredOptions(const Ipopt::SmartPtr<Ipopt::RegisteredOptions> registered) {
  forget();
  OptionsList::SetRegisteredOptions(registered);
}

bool IpoptOptionCache::SetStringValue(const std::string& tag, const std::string& value, bool allow_clobber,
                                      bool dont_print) {
  forget(tag);
  return OptionsList::SetStringValue(tag, value, allow_clobber, dont_print);
}

bool IpoptOptionCache::SetNumericValue(const std::string& tag, Ipopt::Number value, bool allow_clobber,
                                       bool dont_print) {
  forget(tag);
  return OptionsList::SetNumericValue(tag, value, allow_clobber, dont_print);
}

bool IpoptOptionCache::SetIntegerValue(const std::string& tag, Ipopt::Index value, bool allow_clobber,
                                       bool dont_print) {
  forget(tag);
  return OptionsList::SetIntegerValue(tag, value, allow_clobber, dont_print);
}

bool IpoptOptionCache::SetStringValueIfUnset(const std::string& tag, const std::string& value, bool allow_clobber,
                                             bool dont_print) {
  forget(tag);
  return OptionsList::SetStringValueIfUnset(tag, value, allow_clobber, dont_print);
}

bool IpoptOptionCache::SetNumericValueIfUnset(const std::string& tag, Ipopt::Number value, bool allow_clobber,
                                              bool dont_print) {
  forget(tag);
  return OptionsList::SetNumericValueIfUnset(tag, value, allow_clobber, dont_print);
}

bool IpoptOptionCache::SetIntegerValueIfUnset(const std::string& tag, Ipopt::Index value, bool allow_clobber,
                                              bool dont_print) {
  forget(tag);
  return OptionsList::SetIntegerValueIfUnset(tag, value, allow_clobber, dont_print);
}

bool IpoptOptionCache::ReadFromStream(const Ipopt::Journalist& journalist, std::istream& is) {
  forget();
  return OptionsList::ReadFromStream(journalist, is);
}

}  // namespace vtol::allocation
