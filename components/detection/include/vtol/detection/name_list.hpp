// Comma-separated name lists of the command line ("--pairs thrust,sideforce",
// "--lockstep det-a,det-b"): split, spaces trimmed; empty items are an error.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace vtol::detection {

// std::invalid_argument on an empty list or an empty item ("a,,b").
inline std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> names;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = text.find(',', begin);
    std::string item = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    const std::size_t first = item.find_first_not_of(' ');
    const std::size_t last = item.find_last_not_of(' ');
    item = first == std::string::npos ? std::string() : item.substr(first, last - first + 1);
    if (item.empty()) throw std::invalid_argument("empty name in list '" + text + "'");
    names.push_back(item);
    if (comma == std::string::npos) return names;
    begin = comma + 1;
  }
}

}  // namespace vtol::detection
