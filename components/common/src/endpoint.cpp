#include "vtol/common/endpoint.hpp"

namespace vtol::bus {

namespace {
const QosProfile& profile_for(Participant& p, const std::string& topic, const std::string& override_name) {
  return p.qos().profile(override_name.empty() ? p.qos().topic(topic).profile : override_name);
}
}  // namespace

dds_entity_t create_writer(Participant& p, const std::string& topic, const reflect::TypeInfo& type,
                           const std::string& profile_override) {
  const dds_entity_t t = p.topic(topic, type.descriptor, type.name);
  const QosPtr qos = make_qos(profile_for(p, topic, profile_override));
  return check(dds_create_writer(p.handle(), t, qos.get(), nullptr), "create writer for " + topic);
}

dds_entity_t create_reader(Participant& p, const std::string& topic, const reflect::TypeInfo& type,
                           const std::string& profile_override) {
  return create_reader(p, topic, type, profile_for(p, topic, profile_override));
}

QosProfile observer_profile(const QosProfile& topic_profile) {
  QosProfile q = topic_profile;
  q.name = topic_profile.name + "/observer";
  q.keep_all = true;
  q.deadline_s = 0.0;
  q.liveliness_lease_s = 0.0;
  return q;
}

dds_entity_t create_reader(Participant& p, const std::string& topic, const reflect::TypeInfo& type,
                           const QosProfile& profile) {
  const dds_entity_t t = p.topic(topic, type.descriptor, type.name);
  const QosPtr qos = make_qos(profile);
  const dds_entity_t r = check(dds_create_reader(p.handle(), t, qos.get(), nullptr), "create reader for " + topic);
  // Data availability drives waitsets; status counters are polled, never consumed by masks.
  check(dds_set_status_mask(r, DDS_DATA_AVAILABLE_STATUS), "set status mask for " + topic);
  return r;
}

ReaderStatus reader_status(dds_entity_t reader) {
  ReaderStatus s;
  dds_requested_deadline_missed_status_t deadline{};
  if (dds_get_requested_deadline_missed_status(reader, &deadline) == DDS_RETCODE_OK) s.deadline_missed_total = deadline.total_count;
  dds_liveliness_changed_status_t liveliness{};
  if (dds_get_liveliness_changed_status(reader, &liveliness) == DDS_RETCODE_OK) {
    s.alive_writers = static_cast<int32_t>(liveliness.alive_count);
    s.not_alive_writers = liveliness.not_alive_count;
  }
  dds_subscription_matched_status_t matched{};
  if (dds_get_subscription_matched_status(reader, &matched) == DDS_RETCODE_OK) s.matched_writers = matched.current_count;
  return s;
}

uint32_t writers_ever_matched(dds_entity_t reader) {
  dds_subscription_matched_status_t matched{};
  if (dds_get_subscription_matched_status(reader, &matched) != DDS_RETCODE_OK) return 0;
  return matched.total_count;
}

uint32_t matched_readers(dds_entity_t writer) {
  dds_publication_matched_status_t matched{};
  if (dds_get_publication_matched_status(writer, &matched) != DDS_RETCODE_OK) return 0;
  return matched.current_count;
}

}  // namespace vtol::bus
