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
constexpr std::size_t kAlignmentBytes = 8;
}  // namespace

bool sample_from_cdr(const std::uint8_t* data, std::size_t size, const dds_topic_descriptor_t& type, void* out) {
  if (size < kHeaderBytes || size > kMaxSampleBytes || data[0] != 0) return false;
  const std::uint8_t kind = data[1];
  if (kind != kCdrBe && kind != kCdrLe && kind != kCdr2Be && kind != kCdr2Le) return false;
  const bool little_endian = (kind & 1) != 0;
  const bool bswap = little_endian != (DDSRT_ENDIAN == DDSRT_LITTLE_ENDIAN);
  const std::uint32_t xcdr = kind >= kCdr2Be ? CDR_ENC_VERSION_2 : CDR_ENC_VERSION_1;
  // Normalising swaps in place: work on a copy, as the reader works on its own buffer.
  // libddsc 0.10.2 checks only 4 of each 8-byte primitive's bytes in XCDR2, so a body cut
  // short there passes and is swapped (big endian) and read past its end, by up to half
  // the 8-byte data it claims (docs/DEPLOYMENT.md "Fuzzing"). The slack, the body's size
  // again, keeps that in our buffer; the bytes normalising says it consumed give the cut
  // away, and such a sample is refused here.
  const auto body_size = static_cast<std::uint32_t>(size - kHeaderBytes);
  std::vector<char> body(2 * std::size_t{body_size} + kAlignmentBytes, '\0');
  std::memcpy(body.data(), data + kHeaderBytes, body_size);
  std::uint32_t offset = 0;
  if (body_size == 0 || dds_stream_normalize_data(body.data(), &offset, body_size, bswap, xcdr, type.m_ops) == nullptr) {
    return false;
  }
  if (offset > body_size) return false;
  std::memset(out, 0, type.m_size);
  dds_istream_t is;
  dds_istream_init(&is, offset, body.data(), xcdr);
  dds_stream_read(&is, static_cast<char*>(out), type.m_ops);
  dds_istream_fini(&is);
  return true;
}

std::string sample_to_cdr(const void* sample, const dds_topic_descriptor_t& type, int xcdr_version, bool big_endian) {
  const bool cdr2 = xcdr_version == 2;
  const std::uint32_t version = cdr2 ? CDR_ENC_VERSION_2 : CDR_ENC_VERSION_1;
  const std::uint8_t kind = static_cast<std::uint8_t>((cdr2 ? kCdr2Be : kCdrBe) | (big_endian ? 0 : 1));
  std::string out{'\0', static_cast<char>(kind), '\0', '\0'};
  if (big_endian) {
    dds_ostreamBE_t os;
    dds_ostreamBE_init(&os, 0, version);
    dds_stream_writeBE(&os, static_cast<const char*>(sample), type.m_ops);
    out.append(reinterpret_cast<const char*>(os.x.m_buffer), os.x.m_index);
    dds_ostreamBE_fini(&os);
  } else {
    dds_ostream_t os;
    dds_ostream_init(&os, 0, version);
    dds_stream_write(&os, static_cast<const char*>(sample), type.m_ops);
    out.append(reinterpret_cast<const char*>(os.m_buffer), os.m_index);
    dds_ostream_fini(&os);
  }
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
