#include "vtol/common/shutdown.hpp"

#include <signal.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>
#include <vector>

namespace vtol {

namespace {
std::atomic<bool> g_stop{false};
std::mutex g_mutex;
std::vector<dds_entity_t> g_guards;

void wake_all() {
  std::lock_guard<std::mutex> lock(g_mutex);
  for (dds_entity_t g : g_guards) dds_set_guardcondition(g, true);
}
}  // namespace

void ShutdownSignal::install() {
  static std::once_flag once;
  std::call_once(once, [] {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set] {
      int sig = 0;
      while (sigwait(&set, &sig) == 0) {
        request();
      }
    }).detach();
  });
}

bool ShutdownSignal::requested() { return g_stop.load(std::memory_order_relaxed); }

void ShutdownSignal::request() {
  g_stop.store(true);
  wake_all();
}

void ShutdownSignal::register_waitset_guard(dds_entity_t guard) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_guards.push_back(guard);
}

void ShutdownSignal::unregister_waitset_guard(dds_entity_t guard) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_guards.erase(std::remove(g_guards.begin(), g_guards.end(), guard), g_guards.end());
}

}  // namespace vtol
