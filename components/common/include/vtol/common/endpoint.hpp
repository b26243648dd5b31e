// Typed writers and readers over the Cyclone C API. The sample type is the idlc-generated
// C struct (vtol_msg_X); its descriptor comes from the generated reflection traits, so a
// wrong type for a topic fails at construction with the topic's name, not at run time.
//
// Readers take with loans (no copy into our memory, loans always returned, even when the
// callback throws). Status counters (deadline missed, liveliness) are read on demand.
#pragma once

#include <dds/dds.h>

#include <array>
#include <cstdint>
#include <string>
#include <type_traits>

#include "vtol/common/dds_error.hpp"
#include "vtol/common/participant.hpp"
#include "vtol_idl_reflection.hpp"

namespace vtol::bus {

// Untyped base: what is common to every endpoint (entity, topic name, QoS profile).
class Endpoint {
 public:
  Endpoint(const Endpoint&) = delete;
  Endpoint& operator=(const Endpoint&) = delete;
  Endpoint(Endpoint&& other) noexcept : entity_(other.entity_), topic_(std::move(other.topic_)) { other.entity_ = 0; }
  virtual ~Endpoint() {
    if (entity_ > 0) dds_delete(entity_);
  }
  dds_entity_t handle() const { return entity_; }
  const std::string& topic_name() const { return topic_; }

 protected:
  Endpoint(dds_entity_t entity, std::string topic) : entity_(entity), topic_(std::move(topic)) {}
  dds_entity_t entity_;
  std::string topic_;
};

// Creates a writer or reader for `topic` with the topic's profile, or an explicit one.
dds_entity_t create_writer(Participant& p, const std::string& topic, const reflect::TypeInfo& type,
                           const std::string& profile_override = "");
dds_entity_t create_reader(Participant& p, const std::string& topic, const reflect::TypeInfo& type,
                           const std::string& profile_override = "");
dds_entity_t create_reader(Participant& p, const std::string& topic, const reflect::TypeInfo& type,
                           const QosProfile& profile);
// The topic's profile as a passive observer (recorder, echo) should request it: same
// reliability and durability, so it matches every writer, keep-all history, and no
// deadline or liveliness demands of its own.
QosProfile observer_profile(const QosProfile& topic_profile);

struct ReaderStatus {
  uint32_t deadline_missed_total = 0;
  int32_t alive_writers = 0;
  uint32_t not_alive_writers = 0;      // matched writers whose liveliness is currently lost
  uint32_t matched_writers = 0;
};

ReaderStatus reader_status(dds_entity_t reader);
uint32_t matched_readers(dds_entity_t writer);
// Every writer `reader` has matched so far, gone ones included: it grows when a writer joins
// (a restarted partner's), where the current count may not have dropped yet.
uint32_t writers_ever_matched(dds_entity_t reader);

// Takes every available sample of `reader` with loans, `batch` at a time, and calls
// fn(const void* sample, const dds_sample_info_t&) for each valid one, oldest first. The
// loans are returned even when fn throws. Returns how many valid samples were handled.
// The one take loop of the layer: typed readers and the topic tool's untyped reader use it.
template <int batch, typename Fn>
int take_loaned(dds_entity_t reader, const std::string& topic, Fn&& fn) {
  int handled = 0;
  for (;;) {
    std::array<void*, batch> samples{};
    std::array<dds_sample_info_t, batch> infos{};
    const dds_return_t n = check(dds_take(reader, samples.data(), infos.data(), batch, batch), "take " + topic);
    if (n == 0) return handled;
    struct LoanGuard {
      dds_entity_t reader;
      void** buf;
      int32_t n;
      ~LoanGuard() { dds_return_loan(reader, buf, n); }
    } guard{reader, samples.data(), n};
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      fn(static_cast<const void*>(samples[i]), infos[i]);
      ++handled;
    }
    if (n < batch) return handled;
  }
}

template <typename T>
class Writer : public Endpoint {
 public:
  Writer(Participant& p, const std::string& topic, const std::string& profile_override = "")
      : Endpoint(create_writer(p, topic, reflect::TopicType<T>::info(), profile_override), topic) {}

  void write(const T& sample) { check(dds_write(entity_, &sample), "write " + topic_); }
  uint32_t matched_readers() const { return bus::matched_readers(entity_); }
};

template <typename T>
class Reader : public Endpoint {
 public:
  static constexpr int kBatch = 16;

  Reader(Participant& p, const std::string& topic, const std::string& profile_override = "")
      : Endpoint(create_reader(p, topic, reflect::TopicType<T>::info(), profile_override), topic) {}

  // Takes every available valid sample, calling fn(const T&, const dds_sample_info_t&) or
  // fn(const T&) for each, oldest first. Returns how many valid samples were handled.
  template <typename Fn>
  int take_each(Fn&& fn) {
    return take_loaned<kBatch>(entity_, topic_, [&](const void* sample, const dds_sample_info_t& info) {
      if constexpr (std::is_invocable_v<Fn, const T&, const dds_sample_info_t&>) {
        fn(*static_cast<const T*>(sample), info);
      } else {
        fn(*static_cast<const T*>(sample));
      }
    });
  }

  // Takes everything available and keeps the newest valid sample in `out`.
  bool take_latest(T& out) {
    return take_each([&](const T& s) { out = s; }) > 0;
  }

  ReaderStatus status() const { return reader_status(entity_); }
};

}  // namespace vtol::bus
