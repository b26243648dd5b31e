// How many samples of a topic came from each source (header.source), for the line a
// component logs at its end: what it heard and from whom. A sample from a source the run
// does not have (a rogue publisher on the domain) shows there, whatever else it did.
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace vtol::bus {

class SourceTally {
 public:
  // Counts one sample; true when it is the first from this source.
  bool count(const std::string& source) { return ++counts_[source] == 1; }
  // "allocator 7501, rogue 12" (sources in name order), or "none".
  std::string text() const {
    std::string out;
    for (const auto& [source, n] : counts_) out += (out.empty() ? "" : ", ") + (source.empty() ? "''" : source) + " " + std::to_string(n);
    return out.empty() ? "none" : out;
  }
  const std::map<std::string, uint64_t>& counts() const { return counts_; }

 private:
  std::map<std::string, uint64_t> counts_;
};

}  // namespace vtol::bus
