// A reader for a topic whose type is known only at run time (from config/qos.yaml and the
// generated field tables): what the topic tool needs to echo, count and record any topic.
#pragma once

#include <functional>
#include <string>

#include "vtol/common/endpoint.hpp"

namespace vtol::topic_tool {

class UntypedReader : public bus::Endpoint {
 public:
  UntypedReader(bus::Participant& p, const std::string& topic, const reflect::TypeInfo& type)
      : Endpoint(bus::create_reader(p, topic, type, bus::observer_profile(p.qos().profile(p.qos().topic(topic).profile))),
                 topic),
        type_(type) {}

  const reflect::TypeInfo& type() const { return type_; }

  // Calls fn(sample pointer) for each valid sample available, oldest first.
  int take_each(const std::function<void(const void*)>& fn) {
    return bus::take_loaned<32>(entity_, topic_, [&](const void* sample, const dds_sample_info_t&) { fn(sample); });
  }

 private:
  const reflect::TypeInfo& type_;
};

// The field table of a topic of the catalog; ConfigError if the topic or its type is unknown.
const reflect::TypeInfo& type_of_topic(const bus::Participant& p, const std::string& topic);

}  // namespace vtol::topic_tool
