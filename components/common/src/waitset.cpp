#include "vtol/common/waitset.hpp"

#include "vtol/common/shutdown.hpp"

namespace vtol::bus {

WaitSet::WaitSet(Participant& p)
    : waitset_(check(dds_create_waitset(p.handle()), "create waitset")),
      guard_(check(dds_create_guardcondition(p.handle()), "create guard condition")) {
  check(dds_waitset_attach(waitset_, guard_, guard_), "attach guard condition");
  ShutdownSignal::register_waitset_guard(guard_);
}

WaitSet::~WaitSet() {
  ShutdownSignal::unregister_waitset_guard(guard_);
  for (dds_entity_t c : conditions_) dds_delete(c);
  dds_delete(guard_);
  dds_delete(waitset_);
}

void WaitSet::attach(const Endpoint& reader) {
  const dds_entity_t cond = check(dds_create_readcondition(reader.handle(), DDS_ANY_STATE),
                                  "create read condition for " + reader.topic_name());
  conditions_.push_back(cond);
  check(dds_waitset_attach(waitset_, cond, cond), "attach reader " + reader.topic_name());
}

void WaitSet::attach(const Endpoint& reader, dds_querycondition_filter_fn filter) {
  const dds_entity_t cond = check(dds_create_querycondition(reader.handle(), DDS_ANY_STATE, filter),
                                  "create query condition for " + reader.topic_name());
  conditions_.push_back(cond);
  check(dds_waitset_attach(waitset_, cond, cond), "attach reader " + reader.topic_name());
}

bool WaitSet::wait(double timeout_s) {
  dds_attach_t triggered[8];
  const dds_duration_t timeout = timeout_s < 0 ? DDS_INFINITY : static_cast<dds_duration_t>(timeout_s * 1e9);
  const dds_return_t n = check(dds_waitset_wait(waitset_, triggered, 8, timeout), "wait on waitset");
  bool data = false;
  for (dds_return_t i = 0; i < n && i < 8; ++i) {
    if (static_cast<dds_entity_t>(triggered[i]) == guard_) {
      dds_set_guardcondition(guard_, false);
    } else {
      data = true;
    }
  }
  return data;
}

void WaitSet::wake() { dds_set_guardcondition(guard_, true); }

}  // namespace vtol::bus
