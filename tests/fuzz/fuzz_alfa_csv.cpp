// Fuzz target: the ALFA topic CSV reader (tools/alfa, `rostopic echo -p` exports). Bad
// rows are an InputError naming file and line; an accepted series is sorted by time with
// one value per requested column and row.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "vtol/alfa/topic_csv.hpp"
#include "vtol/common/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto s = vtol::alfa::read_topic_csv(in, "fuzz.csv", {"field.commanded", "field.measured"});
    if (!std::is_sorted(s.time_ns.begin(), s.time_ns.end())) std::abort();
    for (const auto& column : s.values) {
      if (column.size() != s.time_ns.size()) std::abort();
    }
  } catch (const vtol::InputError&) {
  }
  return 0;
}
