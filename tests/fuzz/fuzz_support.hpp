// What every fuzz target shares: turning fuzz bytes into a topic sample the way a DDS
// reader does, and the repository's own config files for the fixed half of an input.
//
// Topic samples are not filled from raw bytes: the bytes are one serialized sample
// (4-byte encapsulation header, then the CDR body) and go through Cyclone DDS's own
// receive-side functions for the generated type (dds_stream_normalize_data checks every
// length, string bound, enumerator and boolean and swaps the byte order; dds_stream_read
// fills the C struct). A sample Cyclone would drop never reaches the node's edge here
// either, so what the targets find is what a peer on the network could send.
#pragma once

#include <dds/dds.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::fuzz {

// Deserialises `data` into `out` (a flat generated struct: no pointers); false when
// Cyclone would refuse the bytes.
bool sample_from_cdr(const std::uint8_t* data, std::size_t size, const dds_topic_descriptor_t& type, void* out);

template <typename T>
bool sample_from_cdr(const std::uint8_t* data, std::size_t size, const dds_topic_descriptor_t& type, T& out) {
  static_assert(sizeof(T) > 0);
  if (type.m_size != sizeof(T)) return false;
  return sample_from_cdr(data, size, type, static_cast<void*>(&out));
}

// A fuzz input holding several samples in arrival order: each one a 2-byte little-endian
// length, then that many bytes of serialized sample. Calls `f(bytes, size)` per sample.
template <typename F>
void for_each_sample(const std::uint8_t* data, std::size_t size, F&& f) {
  while (size >= 2) {
    const std::size_t n = std::min<std::size_t>(data[0] | (std::size_t{data[1]} << 8), size - 2);
    f(data + 2, n);
    data += 2 + n;
    size -= 2 + n;
  }
}

// Serialises a sample as a writer would (CDR, little endian, with its header): the seeds.
// xcdr_version 2 and big_endian give the other encodings a peer may send.
std::string sample_to_cdr(const void* sample, const dds_topic_descriptor_t& type, int xcdr_version = 1,
                          bool big_endian = false);
// The same with the 2-byte length of for_each_sample in front.
std::string framed_sample(const void* sample, const dds_topic_descriptor_t& type);

// A file of the repository (relative to its root), e.g. "config/vehicle/tiltrotor.yaml".
std::string repo_path(const std::string& relative);

// config/vehicle/tiltrotor.yaml, read once.
const vehicle::VehicleDescription& tiltrotor();

}  // namespace vtol::fuzz
