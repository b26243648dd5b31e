// Clean shutdown on SIGINT/SIGTERM. `install()` (first thing in main, before any thread
// exists) blocks both signals in every thread and starts a watcher thread that waits for
// them with sigwait: no work happens in a signal handler. On a signal the watcher sets the
// stop flag and wakes every waitset, so loops exit promptly and destructors run.
#pragma once

#include <dds/dds.h>

namespace vtol {

class ShutdownSignal {
 public:
  static void install();
  static bool requested();
  static void request();               // as if a signal arrived (tests, fatal paths)
  static void register_waitset_guard(dds_entity_t guard);
  static void unregister_waitset_guard(dds_entity_t guard);
};

}  // namespace vtol
