// Not a fuzz target: a check, run with them, that sample_from_cdr refuses every topic sample
// cut short, in CDR and CDR2, and the inputs kept in tests/fuzz/findings/. libddsc 0.10.2
// accepts a CDR2 body cut inside its last 8-byte member (fuzz_support.cpp); without the
// harness's own length check its read runs past the sample, which faults only by chance.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "allocation.h"
#include "control.h"
#include "detection.h"
#include "fault.h"
#include "fuzz_support.hpp"
#include "plant.h"
#include "sensing.h"

namespace {

int failures = 0;

void expect(bool ok, const std::string& what) {
  if (!ok) {
    std::fprintf(stderr, "FAIL: %s\n", what.c_str());
    ++failures;
  }
}

bool accepts(const std::string& bytes, const dds_topic_descriptor_t& type) {
  std::vector<unsigned char> sample(type.m_size);
  return vtol::fuzz::sample_from_cdr(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), type,
                                     static_cast<void*>(sample.data()));
}

// A zeroed sample (every enumerator, boolean and bounded string is then valid) cut short by
// any number of bytes must be refused, in either byte order; the whole one accepted.
void check_cuts(const dds_topic_descriptor_t& type) {
  const std::vector<unsigned char> zero(type.m_size, 0);
  for (const int xcdr : {1, 2}) {
    for (const bool big_endian : {false, true}) {
      const std::string whole = vtol::fuzz::sample_to_cdr(zero.data(), type, xcdr, big_endian);
      const std::string name =
          std::string(type.m_typename) + " CDR" + (xcdr == 2 ? "2" : "") + (big_endian ? " BE" : " LE");
      expect(accepts(whole, type), name + ": the whole sample is refused");
      for (std::size_t cut = 1; cut < whole.size() - 4; ++cut) {
        expect(!accepts(whole.substr(0, whole.size() - cut), type),
               name + ": accepted with " + std::to_string(cut) + " byte(s) cut");
      }
    }
  }
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

int main() {
  for (const dds_topic_descriptor_t* type :
       {&vtol_msg_ActuatorCommand_desc, &vtol_msg_AllocationStatus_desc, &vtol_msg_ControlSetpoint_desc,
        &vtol_msg_WrenchSetpoint_desc, &vtol_msg_PairResidual_desc, &vtol_msg_Alarm_desc, &vtol_msg_FaultReport_desc,
        &vtol_msg_FaultInjection_desc, &vtol_msg_VehicleState_desc, &vtol_msg_ActuatorState_desc,
        &vtol_msg_SensorData_desc, &vtol_msg_SignalFrame_desc}) {
    check_cuts(*type);
  }
  expect(!accepts(read_file(vtol::fuzz::repo_path("tests/fuzz/findings/control_setpoint_cdr2_read_beyond_sample.bin")),
                  vtol_msg_ControlSetpoint_desc),
         "the kept ControlSetpoint finding is accepted");
  std::printf("check_cut_samples: %d failure(s)\n", failures);
  return failures == 0 ? 0 : 1;
}
