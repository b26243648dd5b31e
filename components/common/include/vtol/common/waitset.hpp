// A waitset in our own thread (the safe default: Cyclone listener callbacks run on its
// threads, where creating or deleting entities can deadlock). Wakes on data for any
// attached reader, on `wake()` (also called by the shutdown watcher), or on timeout.
#pragma once

#include <dds/dds.h>

#include <vector>

#include "vtol/common/endpoint.hpp"

namespace vtol::bus {

class WaitSet {
 public:
  explicit WaitSet(Participant& p);
  ~WaitSet();
  WaitSet(const WaitSet&) = delete;
  WaitSet& operator=(const WaitSet&) = delete;

  // Wakes when `reader` holds any sample.
  void attach(const Endpoint& reader);
  // Wakes when `reader` holds a sample `filter` passes (a query condition: the filter runs
  // on Cyclone's receive thread as each sample arrives).
  void attach(const Endpoint& reader, dds_querycondition_filter_fn filter);
  // Blocks until data, wake() or timeout. Returns false on timeout or wake, true on data.
  bool wait(double timeout_s);
  // Makes a current or the next wait() return at once (thread-safe).
  void wake();

 private:
  dds_entity_t waitset_;
  dds_entity_t guard_;
  std::vector<dds_entity_t> conditions_;
};

}  // namespace vtol::bus
