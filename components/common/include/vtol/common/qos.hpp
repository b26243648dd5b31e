// QoS profiles by name and the topic table, loaded from config/qos.yaml: the one place
// where topic names, their types and their QoS live (DESIGN: not scattered through mains).
//
// A profile is a plain description (reliability, history, durability, deadline,
// liveliness); `make_qos` turns it into a Cyclone dds_qos_t. Unknown profiles, unknown
// keys and wrong types are ConfigErrors naming file, line and field.
#pragma once

#include <dds/dds.h>

#include <map>
#include <memory>
#include <string>

#include "vtol/common/config.hpp"

namespace vtol::bus {

struct QosProfile {
  std::string name;
  bool reliable = true;
  bool keep_all = false;
  int depth = 1;                       // keep-last depth
  bool transient_local = false;
  int durability_service_depth = 1;    // history a late joiner receives (transient-local)
  double deadline_s = 0.0;             // 0 = none
  double liveliness_lease_s = 0.0;     // automatic liveliness lease; 0 = infinite
  double max_blocking_s = 0.1;         // reliable writer blocking limit
};

struct TopicEntry {
  std::string name;
  std::string type;                    // IDL struct name
  std::string profile;
};

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

QosPtr make_qos(const QosProfile& profile);

class QosCatalog {
 public:
  static QosCatalog load(const std::string& path);
  static QosCatalog parse(const ConfigNode& root);

  const QosProfile& profile(const std::string& name) const;   // ConfigError when unknown
  const TopicEntry& topic(const std::string& name) const;     // ConfigError when unknown
  const std::map<std::string, TopicEntry>& topics() const { return topics_; }
  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::map<std::string, QosProfile> profiles_;
  std::map<std::string, TopicEntry> topics_;
};

}  // namespace vtol::bus
