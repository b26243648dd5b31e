// `vtol-topic list`: topics seen through DDS discovery (any participant on the domain,
// ours or not), with their type and how many writers and readers each has.
#include <dds/dds.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <thread>

#include "commands.hpp"
#include "vtol/common/dds_error.hpp"

namespace vtol::topic_tool {

namespace {
struct Seen {
  std::string type;
  std::set<std::string> writers;
  std::set<std::string> readers;
};

std::string key_text(const dds_guid_t& g) { return std::string(reinterpret_cast<const char*>(g.v), sizeof g.v); }

void collect(dds_entity_t reader, bool writers, dds_instance_handle_t own, std::map<std::string, Seen>& seen) {
  void* samples[64] = {nullptr};
  dds_sample_info_t infos[64];
  const dds_return_t n = bus::check(dds_read(reader, samples, infos, 64, 64), "read built-in topic");
  for (int i = 0; i < n; ++i) {
    if (!infos[i].valid_data || infos[i].instance_state != DDS_IST_ALIVE) continue;
    const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
    if (e->participant_instance_handle == own) continue;  // this tool's own readers
    Seen& s = seen[e->topic_name];
    s.type = e->type_name;
    (writers ? s.writers : s.readers).insert(key_text(e->key));
  }
  if (n > 0) dds_return_loan(reader, samples, n);
}
}  // namespace

int list_topics(bus::Participant& p, const CommandLine& args) {
  const double wait_s = args.get_double("wait", 1.5);
  const dds_entity_t pubs = bus::check(dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
                                       "create publication reader");
  const dds_entity_t subs = bus::check(dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr),
                                       "create subscription reader");
  dds_instance_handle_t own = 0;
  bus::check(dds_get_instance_handle(p.handle(), &own), "get own handle");
  std::this_thread::sleep_for(std::chrono::duration<double>(wait_s));  // let discovery complete
  std::map<std::string, Seen> seen;
  collect(pubs, true, own, seen);
  collect(subs, false, own, seen);
  if (seen.empty()) {
    std::printf("no topics discovered on domain %d within %.1f s\n", p.domain_id(), wait_s);
    return 0;
  }
  std::printf("%-20s %-32s %8s %8s\n", "topic", "type", "writers", "readers");
  for (const auto& [name, s] : seen) {
    std::printf("%-20s %-32s %8zu %8zu\n", name.c_str(), s.type.c_str(), s.writers.size(), s.readers.size());
  }
  return 0;
}

}  // namespace vtol::topic_tool
