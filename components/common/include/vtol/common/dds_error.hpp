// DDS return codes turned into exceptions carrying the code's text and what was attempted.
#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>

namespace vtol::bus {

class DdsError : public std::runtime_error {
 public:
  DdsError(const std::string& what_failed, dds_return_t code)
      : std::runtime_error(what_failed + ": " + dds_strretcode(code)), code_(code) {}
  dds_return_t code() const { return code_; }

 private:
  dds_return_t code_;
};

// Returns `rc` when it is a valid entity or a non-negative result, else throws.
inline dds_return_t check(dds_return_t rc, const std::string& what_failed) {
  if (rc < 0) throw DdsError(what_failed, rc);
  return rc;
}

}  // namespace vtol::bus
