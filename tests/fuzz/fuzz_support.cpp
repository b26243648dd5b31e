#include "fuzz_support.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/q_protocol.h>
#include <dds/ddsrt/endian.h>

#include <cstring>
#include <vector>

namespace vtol::fuzz {

namespace {
// Encapsulation identifiers (second byte of the header; RTPS 10.5 / XTypes 7.6.3.1.2).
constexpr std::uint8_t kCdrBe = 0x00, kCdrLe = 0x01, kCdr2Be = 0x06, kCdr2Le = 0x07;
constexpr std::size_t kHeaderBytes = 4;
constexpr std::size_t kMaxSampleBytes = 1 << 16;  // far above any of our flat samples
}  // namespace

bool sample_from_cdr(const std::uint8_t* data, std::size_t size, const dds_topic_descriptor_t& type, void* out) {
  if (size < kHeaderBytes || size > kMaxSampleBytes || data[0] != 0) return false;
  const std::uint8_t kind = data[1];
  if (kind != kCdrBe && kind != kCdrLe && kind != kCdr2Be && kind != kCdr2Le) return false;
  const bool little_endian = (kind & 1) != 0;
  const bool bswap = little_endian != (DDSRT_ENDIAN == DDSRT_LITTLE_ENDIAN);
  const std::uint32_t xcdr = kind >= kCdr2Be ? CDR_ENC_VERSION_2 : CDR_ENC_VERSION_1;
  // Normalising swaps in place: work on a copy, as the reader works on its own buffer.
  std::vector<char> body(data + kHeaderBytes, data + size);
  const auto body_size = static_cast<std::uint32_t>(body.size());
  std::uint32_t offset = 0;
  if (body.empty() || dds_stream_normalize_data(body.data(), &offset, body_size, bswap, xcdr, type.m_ops) == nullptr) return false;
  std::memset(out, 0, type.m_size);
  dds_istream_t is;
  dds_istream_init(&is, offset, body.data(), xcdr);
  dds_stream_read(&is, static_cast<char*>(out), type.m_ops);
  dds_istream_fini(&is);
  return true;
}

std::string sample_to_cdr(const void* sample, const dds_topic_descriptor_t& type) {
  dds_ostream_t os;
  dds_ostream_init(&os, 0, CDR_ENC_VERSION_1);
  dds_stream_write(&os, static_cast<const char*>(sample), type.m_ops);
  std::string out{'\0', static_cast<char>(kCdrLe), '\0', '\0'};
  out.append(reinterpret_cast<const char*>(os.m_buffer), os.m_index);
  dds_ostream_fini(&os);
  return out;
}

std::string framed_sample(const void* sample, const dds_topic_descriptor_t& type) {
  const std::string cdr = sample_to_cdr(sample, type);
  return std::string{static_cast<char>(cdr.size() & 0xff), static_cast<char>(cdr.size() >> 8)} + cdr;
}

std::string repo_path(const std::string& relative) { return std::string(VTOL_SOURCE_DIR) + "/" + relative; }

const vehicle::VehicleDescription& tiltrotor() {
  static const vehicle::VehicleDescription vehicle = vehicle::load_vehicle(repo_path("config/vehicle/tiltrotor.yaml"));
  return vehicle;
}

}  // namespace vtol::fuzz
