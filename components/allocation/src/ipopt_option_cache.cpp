// The option table in front of Ipopt's options list (see ipopt_option_cache.hpp).
#include "vtol/allocation/ipopt_option_cache.hpp"

#include <cctype>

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

namespace {

// Whether a read of `read_tag` can see the option set as `set_tag`: the list finds a read
// under prefix + name or under the name alone, case-insensitively, so a set of
// "resto.mu_init" or "mu_init" reaches every read of "mu_init".
bool same_option(const std::string& read_tag, const std::string& set_tag) {
  const std::size_t dot = set_tag.rfind('.');
  const std::size_t start = dot == std::string::npos ? 0 : dot + 1;
  if (read_tag.size() != set_tag.size() - start) return false;
  for (std::size_t i = 0; i < read_tag.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(read_tag[i])) !=
        std::tolower(static_cast<unsigned char>(set_tag[start + i]))) {
      return false;
    }
  }
  return true;
}

template <typename Table>
void erase_option(Table& table, const std::string& set_tag) {
  for (auto it = table.begin(); it != table.end();) {
    it = same_option(it->first, set_tag) ? table.erase(it) : std::next(it);
  }
}

}  // namespace

void IpoptOptionCache::forget(const std::string& tag) {
  erase_option(strings_, tag);
  erase_option(enums_, tag);
  erase_option(bools_, tag);
  erase_option(numbers_, tag);
  erase_option(integers_, tag);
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
