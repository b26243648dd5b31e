// Ipopt's options list, answering a repeated read of an option from a table until the
// list changes. The Ipopt solvers' applications use it (src/ipopt_solver.cpp).
//
// Every solve re-initialises Ipopt's algorithm (ReOptimizeTNLP does by design), and each
// strategy object then reads its options again by name: a look-up in the registered
// options, a lower-cased copy of the name, a look-up in the list and, for a number,
// strtod of the stored string. For the 18-variable allocation QP the cache removed 16 %
// of a step's instructions (docs/BENCHMARKS.md). The values change only when an option is
// set, so the first read of a (name, prefix) asks the list and stores the answer; setting
// an option forgets the answers about it, any other change of the list all of them.
// Ipopt reads its options through the virtual getters of OptionsList and
// IpoptApplication takes the list in a public constructor: the algorithm and its
// iterates are unchanged.
#pragma once

#include <coin/IpOptionsList.hpp>

#include <string>
#include <unordered_map>
#include <vector>

namespace vtol::allocation {

class IpoptOptionCache final : public Ipopt::OptionsList {
 public:
  IpoptOptionCache(const Ipopt::SmartPtr<Ipopt::RegisteredOptions>& registered,
                   const Ipopt::SmartPtr<Ipopt::Journalist>& journalist)
      : OptionsList(registered, journalist) {}

  // Reads: the list's answer (found, and the value or its default), stored on first use.
  bool GetStringValue(const std::string& tag, std::string& value, const std::string& prefix) const override;
  bool GetEnumValue(const std::string& tag, Ipopt::Index& value, const std::string& prefix) const override;
  bool GetBoolValue(const std::string& tag, bool& value, const std::string& prefix) const override;
  bool GetNumericValue(const std::string& tag, Ipopt::Number& value, const std::string& prefix) const override;
  bool GetIntegerValue(const std::string& tag, Ipopt::Index& value, const std::string& prefix) const override;

  // Changes: the answers they can change are forgotten, then the list is changed.
  void operator=(const OptionsList& source) override;
  void clear() override;
  void SetRegisteredOptions(const Ipopt::SmartPtr<Ipopt::RegisteredOptions> registered) override;
  bool SetStringValue(const std::string& tag, const std::string& value, bool allow_clobber = true,
                      bool dont_print = false) override;
  bool SetNumericValue(const std::string& tag, Ipopt::Number value, bool allow_clobber = true,
                       bool dont_print = false) override;
  bool SetIntegerValue(const std::string& tag, Ipopt::Index value, bool allow_clobber = true,
                       bool dont_print = false) override;
  bool SetStringValueIfUnset(const std::string& tag, const std::string& value, bool allow_clobber = true,
                             bool dont_print = false) override;
  bool SetNumericValueIfUnset(const std::string& tag, Ipopt::Number value, bool allow_clobber = true,
                              bool dont_print = false) override;
  bool SetIntegerValueIfUnset(const std::string& tag, Ipopt::Index value, bool allow_clobber = true,
                              bool dont_print = false) override;
  bool ReadFromStream(const Ipopt::Journalist& journalist, std::istream& is) override;

 private:
  template <typename T>
  struct Answer {
    std::string prefix;
    bool found;
    T value;
  };
  // By option name, then by prefix (almost always one: "").
  template <typename T>
  using Table = std::unordered_map<std::string, std::vector<Answer<T>>>;

  template <typename T, typename Read>
  static bool answer(Table<T>& table, const std::string& tag, const std::string& prefix, T& value, Read read);
  void forget();                        // every answer
  void forget(const std::string& tag);  // the answers about the option set as `tag`

  mutable Table<std::string> strings_;
  mutable Table<Ipopt::Index> enums_;
  mutable Table<bool> bools_;
  mutable Table<Ipopt::Number> numbers_;
  mutable Table<Ipopt::Index> integers_;
};

}  // namespace vtol::allocation
