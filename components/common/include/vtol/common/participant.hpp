// A DDS domain participant plus the QoS catalog its readers and writers are made from.
//
// On first use in a process it points Cyclone at config/dds/cyclonedds.xml (unless
// CYCLONEDDS_URI is already set), so every process of the stack shares the loopback setup
// that allows more than 10 participants per host. The domain id comes from the options,
// else $VTOL_DOMAIN_ID, else 0: tests pick their own domain so parallel runs never meet.
#pragma once

#include <dds/dds.h>

#include <map>
#include <mutex>
#include <string>

#include "vtol/common/qos.hpp"

namespace vtol::bus {

struct BusOptions {
  int domain_id = -1;                  // -1: $VTOL_DOMAIN_ID or 0
  std::string qos_file;                // empty: config/qos.yaml
  std::string dds_config_file;         // empty: config/dds/cyclonedds.xml
};

int domain_from_environment();

class Participant {
 public:
  explicit Participant(const BusOptions& options = {});
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  dds_entity_t handle() const { return participant_; }
  int domain_id() const { return domain_id_; }
  const QosCatalog& qos() const { return catalog_; }

  // The topic entity for a name of the catalog, created once; its IDL type must be the
  // descriptor given, else a ConfigError names the mismatch.
  dds_entity_t topic(const std::string& name, const dds_topic_descriptor_t* descriptor, const char* type_name);

 private:
  int domain_id_;
  QosCatalog catalog_;
  dds_entity_t participant_;
  std::mutex mutex_;
  std::map<std::string, dds_entity_t> topics_;
};

}  // namespace vtol::bus
