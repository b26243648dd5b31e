#include "vtol/common/qos.hpp"


namespace vtol::bus {

namespace {

dds_duration_t to_duration(double seconds) {
  return seconds <= 0.0 ? DDS_INFINITY : static_cast<dds_duration_t>(seconds * 1e9);
}

QosProfile parse_profile(const std::string& name, const ConfigNode& n) {
  n.allow_only({"reliability", "history", "depth", "durability", "durability_service_depth", "deadline_ms",
                "liveliness_lease_ms", "max_blocking_ms"});
  QosProfile p;
  p.name = name;
  const std::string reliability = n.get_string_or("reliability", "reliable");
  if (reliability == "reliable") {
    p.reliable = true;
  } else if (reliability == "best_effort") {
    p.reliable = false;
  } else {
    n.fail("reliability", "must be 'reliable' or 'best_effort', got '" + reliability + "'");
  }
  const std::string history = n.get_string_or("history", "keep_last");
  if (history == "keep_all") {
    p.keep_all = true;
  } else if (history != "keep_last") {
    n.fail("history", "must be 'keep_last' or 'keep_all', got '" + history + "'");
  }
  p.depth = n.has("depth") ? static_cast<int>(n.get_int_in("depth", 1, 100000)) : 1;
  const std::string durability = n.get_string_or("durability", "volatile");
  if (durability == "transient_local") {
    p.transient_local = true;
  } else if (durability != "volatile") {
    n.fail("durability", "must be 'volatile' or 'transient_local', got '" + durability + "'");
  }
  p.durability_service_depth =
      n.has("durability_service_depth") ? static_cast<int>(n.get_int_in("durability_service_depth", 1, 100000)) : p.depth;
  p.deadline_s = n.has("deadline_ms") ? n.get_double_in("deadline_ms", 0.0, 3.6e6) / 1e3 : 0.0;
  p.liveliness_lease_s = n.has("liveliness_lease_ms") ? n.get_double_in("liveliness_lease_ms", 0.0, 3.6e6) / 1e3 : 0.0;
  p.max_blocking_s = n.has("max_blocking_ms") ? n.get_double_in("max_blocking_ms", 0.0, 6e4) / 1e3 : 0.1;
  return p;
}

}  // namespace

QosPtr make_qos(const QosProfile& p) {
  QosPtr q(dds_create_qos());
  dds_qset_reliability(q.get(), p.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
                       to_duration(p.max_blocking_s));
  dds_qset_history(q.get(), p.keep_all ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST, p.depth);
  if (p.transient_local) {
    dds_qset_durability(q.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
    // Late joiners get history from the durability service, not the writer's history.
    dds_qset_durability_service(q.get(), 0, p.keep_all ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST,
                                p.durability_service_depth, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED);
  } else {
    dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
  }
  if (p.deadline_s > 0.0) dds_qset_deadline(q.get(), to_duration(p.deadline_s));
  if (p.liveliness_lease_s > 0.0) dds_qset_liveliness(q.get(), DDS_LIVELINESS_AUTOMATIC, to_duration(p.liveliness_lease_s));
  return q;
}

QosCatalog QosCatalog::load(const std::string& path) { return parse(ConfigNode::load_file(path)); }

QosCatalog QosCatalog::parse(const ConfigNode& root) {
  QosCatalog c;
  c.source_ = root.file();
  root.allow_only({"profiles", "topics"});
  const ConfigNode profiles = root["profiles"];
  for (const auto& name : profiles.keys()) c.profiles_[name] = parse_profile(name, profiles[name]);
  const ConfigNode topics = root["topics"];
  for (const auto& name : topics.keys()) {
    const ConfigNode t = topics[name];
    t.allow_only({"type", "profile"});
    TopicEntry e{name, t.get_string("type"), t.get_string("profile")};
    if (!c.profiles_.count(e.profile)) t.fail("profile", "unknown QoS profile '" + e.profile + "'");
    c.topics_[name] = e;
  }
  return c;
}

const QosProfile& QosCatalog::profile(const std::string& name) const {
  const auto it = profiles_.find(name);
  if (it == profiles_.end()) throw ConfigError(source_, 0, "profiles." + name, "unknown QoS profile");
  return it->second;
}

const TopicEntry& QosCatalog::topic(const std::string& name) const {
  const auto it = topics_.find(name);
  if (it == topics_.end()) throw ConfigError(source_, 0, "topics." + name, "unknown topic");
  return it->second;
}

}  // namespace vtol::bus
