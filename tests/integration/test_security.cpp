// DDS Security (docs/DEPLOYMENT.md, "DDS Security"): the material deploy/security/make_security.sh
// makes grants each process exactly its topics; a missing or bad file is one clear error and
// exit 2; a rogue participant publishing ActuatorCommand and FaultReport is heard by the
// plant and the allocator on an open domain, and never on a secured one (unauthenticated,
// with a valid identity whose permissions do not grant the writes, with that identity and
// permissions it signed itself, with an identity of another CA); a secured flight is the
// unsecured one, sample for sample.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "main_job_support.hpp"

using namespace std::chrono_literals;
using vtol::testing::bin_path;
using vtol::testing::ChildProcess;
using vtol::testing::json_value;
using vtol::testing::read_file;

namespace {

const std::string kSource = VTOL_SOURCE_DIR;

int shell(const std::string& command) {
  const int rc = std::system(("cd " + kSource + " && " + command).c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// The topics a permissions document grants, "publish" or "subscribe".
std::vector<std::string> granted(const std::string& permissions_xml, const std::string& kind) {
  const std::string xml = read_file(permissions_xml);
  std::vector<std::string> topics;
  const std::regex section("<" + kind + ">([\\s\\S]*?)</" + kind + ">");
  const std::regex topic("<topic>([^<]*)</topic>");
  for (std::sregex_iterator s(xml.begin(), xml.end(), section), end; s != end; ++s) {
    const std::string body = (*s)[1];
    for (std::sregex_iterator t(body.begin(), body.end(), topic); t != end; ++t) topics.push_back((*t)[1]);
  }
  return topics;
}

bool has(const std::vector<std::string>& v, const std::string& x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// The value of the last log line starting with `prefix` after the component's tag.
std::string logged(const std::string& log_file, const std::string& prefix) {
  std::istringstream in(read_file(log_file));
  std::string line, value = "<no line '" + prefix + "' in " + log_file + ">";
  for (std::string l; std::getline(in, l);) {
    const auto at = l.find(prefix);
    if (at != std::string::npos) value = l.substr(at + prefix.size());
  }
  return value;
}

class Security : public ::testing::Test {
 protected:
  void SetUp() override {
    vtol::testing::isolate_dds_domain();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // The stack's material in `out` (made once per test: a second CA for the foreign rogue).
  void make(const std::string& out) { ASSERT_EQ(shell("deploy/security/make_security.sh " + out + " >/dev/null"), 0); }

  // CYCLONEDDS_URI for a process with the Security fragment `fragment` (none: open domain).
  static std::string uri(const std::string& fragment = "") {
    std::string u = "CYCLONEDDS_URI=file://" + kSource + "/config/dds/cyclonedds.xml";
    return fragment.empty() ? u : u + ",file://" + fragment;
  }

  const std::string dir_ = ::testing::TempDir() + "vtol_security_" + std::to_string(getpid());
  const std::string sec_ = dir_ + "/security";
};

// What the three rogues with an identity join with, made from the stack's material `sec`
// and a second deployment's `foreign`.
struct RogueFiles {
  std::string permitted_no_write;  // the monitor identity: subscribes to everything, publishes nothing
  std::string self_signed;         // that identity, with permissions to publish anything signed by another CA
  std::string foreign_ca;          // another deployment's monitor, granted everything by its own CA
};

// `fragment` with permissions rewritten from `permissions_xml` to publish everything, signed
// by the foreign CA, which the forger trusts for permissions (and governance): written to OUT.
std::string forge(const std::string& fragment, const std::string& permissions_xml, const std::string& foreign, const std::string& out) {
  const std::string cmd =
      "sed 's|<subscribe>|<publish><topics><topic>*</topic></topics></publish><subscribe>|' " + permissions_xml + " > " + out +
      ".xml && openssl smime -sign -in " + out + ".xml -text -out " + out + ".p7s -signer " + foreign + "/ca/ca_cert.pem -inkey " +
      foreign + "/ca/ca_key.pem && sed -e 's|<PermissionsCA>file:[^<]*|<PermissionsCA>file:" + foreign +
      "/ca/ca_cert.pem|' -e 's|<Governance>file:[^<]*|<Governance>file:" + foreign + "/governance.p7s|' -e 's|<Permissions>file:[^<]*|<Permissions>file:" +
      out + ".p7s|' " + fragment + " > " + out + "_cyclonedds.xml";
  EXPECT_EQ(shell(cmd), 0) << cmd;
  return out + "_cyclonedds.xml";
}

RogueFiles make_rogue_files(const std::string& sec, const std::string& foreign, const std::string& out) {
  return {sec + "/monitor/cyclonedds.xml",
          forge(sec + "/monitor/cyclonedds.xml", sec + "/monitor/permissions.xml", foreign, out + "/self_signed"),
          forge(foreign + "/monitor/cyclonedds.xml", foreign + "/monitor/permissions.xml", foreign, out + "/foreign")};
}

}  // namespace

TEST_F(Security, TheMaterialGrantsEachProcessItsOwnTopicsAndIsMadeAgainUnchanged) {
  make(sec_);
  EXPECT_EQ(shell("deploy/security/check_security.sh " + sec_), 0);
  // Who may write what the plant and the allocator act on: exactly their writers in the code.
  const std::vector<std::string> ids{"plant", "sensing", "controller", "allocator", "identifier", "detector",
                                     "scenario", "recorder", "monitor", "bench"};
  for (const auto& id : ids) {
    const auto pub = granted(sec_ + "/" + id + "/permissions.xml", "publish");
    EXPECT_EQ(has(pub, "ActuatorCommand"), id == "allocator") << id;
    EXPECT_EQ(has(pub, "FaultReport"), id == "scenario" || id == "identifier") << id;
    EXPECT_EQ(has(pub, "FaultInjection"), false) << id;
    EXPECT_FALSE(has(pub, "*")) << id;
    struct stat key {};
    ASSERT_EQ(stat((sec_ + "/" + id + "/key.pem").c_str(), &key), 0) << id;
    EXPECT_EQ(key.st_mode & 0077, 0u) << id << "'s key is readable by others";
  }
  EXPECT_TRUE(has(granted(sec_ + "/plant/permissions.xml", "subscribe"), "ActuatorCommand"));
  EXPECT_TRUE(has(granted(sec_ + "/allocator/permissions.xml", "subscribe"), "FaultReport"));
  EXPECT_TRUE(has(granted(sec_ + "/recorder/permissions.xml", "subscribe"), "*"));
  // Made again: the CA and every key and certificate kept, the documents signed again.
  const std::string ca = read_file(sec_ + "/ca/ca_cert.pem"), key = read_file(sec_ + "/allocator/key.pem");
  make(sec_);
  EXPECT_EQ(read_file(sec_ + "/ca/ca_cert.pem"), ca);
  EXPECT_EQ(read_file(sec_ + "/allocator/key.pem"), key);
  EXPECT_EQ(shell("deploy/security/check_security.sh " + sec_ + " >/dev/null"), 0);
}

TEST_F(Security, AMissingOrBadFileIsOneClearErrorAndExitTwo) {
  make(sec_);
  // No material where it should be: component.sh says so before anything starts.
  ChildProcess missing({"/bin/bash", kSource + "/deploy/component.sh", "allocator"},
                       {"VTOL_SECURITY=" + dir_ + "/nowhere", "VTOL_BIN=" + std::string(VTOL_BIN_DIR)});
  EXPECT_EQ(missing.wait(20s), 2);
  // A certificate and key of another CA: Cyclone refuses the participant, the process says so, exit 2.
  make(dir_ + "/foreign");
  std::filesystem::copy_file(sec_ + "/allocator/cyclonedds.xml", dir_ + "/bad.xml");
  ASSERT_EQ(shell("sed -i 's|" + sec_ + "/allocator/|" + dir_ + "/foreign/allocator/|' " + dir_ + "/bad.xml"), 0);
  ChildProcess bad({bin_path("vtol-allocator")}, {uri(dir_ + "/bad.xml"), "VTOL_SECURITY=" + sec_});
  EXPECT_EQ(bad.wait(20s), 2) << "a participant refused by DDS Security must end the process, exit 2";
  // Permissions signed by someone else: run.sh checks the material first and names the file.
  std::filesystem::copy_file(dir_ + "/foreign/plant/permissions.p7s", sec_ + "/plant/permissions.p7s",
                             std::filesystem::copy_options::overwrite_existing);
  ChildProcess job({"/bin/bash", kSource + "/deploy/run.sh", "hover_nominal", "--security", sec_, "--out", dir_ + "/out"},
                   {"BUILD_DIR=" + std::filesystem::path(VTOL_BIN_DIR).parent_path().string()});
  EXPECT_EQ(job.wait(60s), 2);
}

// The same short flight with the same rogues, on an open domain and on a secured one.
class SecuredFlight : public Security {
 protected:
  // hover_nominal cut to 3 s (the mission is not finished: the verdict fails, the flight is flown).
  std::string short_hover() {
    std::filesystem::create_directories(dir_ + "/short");
    const std::string file = dir_ + "/short/hover_nominal.yaml";
    EXPECT_EQ(shell("sed 's/^duration_s: 30.0/duration_s: 3.0/' config/scenarios/hover_nominal.yaml > " + file), 0);
    return file;
  }
  int fly(const std::string& scenario, const std::string& knowledge, const std::vector<std::string>& extra = {}) {
    return vtol::testing::run_main_job(scenario, knowledge, dir_ + "/out", extra);
  }
  std::unique_ptr<ChildProcess> rogue(const std::string& source, const std::string& fragment) {
    auto p = std::make_unique<ChildProcess>(std::vector<std::string>{bin_path("vtol-rogue"), "--source", source, "--rate", "5"},
                                            std::vector<std::string>{uri(fragment)});
    EXPECT_TRUE(p->wait_for_line("ready", 20s)) << source;
    return p;
  }
  // Stops a rogue; returns everything it printed after `ready`.
  static std::string stop(ChildProcess& p) {
    p.signal(SIGTERM);
    std::string out;
    while (auto line = p.read_line(10s)) out += *line + "\n";
    EXPECT_EQ(p.wait(10s), 0);
    return out;
  }
};

TEST_F(SecuredFlight, OnAnOpenDomainTheRogueIsHeardByThePlantAndTheAllocator) {
  // What the secured test below must not see, seen: it can fail.
  auto open_rogue = rogue("rogue", "");
  fly(short_hover(), "known");
  const std::string out = stop(*open_rogue);
  const std::string logs = dir_ + "/out/hover_nominal/nominal/logs/";
  EXPECT_NE(logged(logs + "plant.log", "ActuatorCommands heard by source: ").find("rogue "), std::string::npos);
  EXPECT_NE(logged(logs + "allocator.log", "FaultReports heard by source: ").find("rogue "), std::string::npos);
  EXPECT_NE(read_file(dir_ + "/out/hover_nominal/nominal/recording/FaultReport.csv").find(",rogue,"), std::string::npos);
  EXPECT_EQ(out.find("matched readers at most 0"), std::string::npos) << out;
}

TEST_F(SecuredFlight, SecuredNoRogueIsEverHeardByThePlantOrTheAllocator) {
  make(sec_);
  make(dir_ + "/foreign");
  const RogueFiles files = make_rogue_files(sec_, dir_ + "/foreign", dir_);
  std::vector<std::pair<std::string, std::unique_ptr<ChildProcess>>> rogues;
  rogues.emplace_back("unauthenticated", rogue("rogue_open", ""));
  rogues.emplace_back("permitted_no_write", rogue("rogue_monitor", files.permitted_no_write));
  rogues.emplace_back("self_signed", rogue("rogue_forged", files.self_signed));
  rogues.emplace_back("foreign_ca", rogue("rogue_foreign", files.foreign_ca));
  fly(short_hover(), "known", {"--security", sec_});
  std::map<std::string, std::string> said;
  for (auto& [name, p] : rogues) said[name] = stop(*p);

  const std::string run = dir_ + "/out/hover_nominal/nominal/";
  EXPECT_EQ(json_value(read_file(run + "summary.json"), "crashed"), "false");
  EXPECT_EQ(json_value(read_file(run + "summary.json"), "duration_s"), "3");
  // The plant heard the allocator only; the allocator no FaultReport at all (nominal).
  const std::string plant_heard = logged(run + "logs/plant.log", "ActuatorCommands heard by source: ");
  EXPECT_TRUE(std::regex_match(plant_heard, std::regex("allocator [0-9]+"))) << plant_heard;
  EXPECT_EQ(logged(run + "logs/allocator.log", "FaultReports heard by source: "), "none");
  // Nor did the recorder, which subscribes to every topic.
  for (const char* topic : {"ActuatorCommand", "FaultReport"}) {
    const std::string csv = read_file(run + "recording/" + topic + ".csv");
    EXPECT_FALSE(csv.empty()) << topic;
    EXPECT_EQ(csv.find(",rogue"), std::string::npos) << topic;
  }
  // How each was kept out: the writes refused to the identity without the grant; the others
  // wrote and were matched by nobody.
  EXPECT_NE(said["permitted_no_write"].find("ActuatorCommand: refused: create writer for ActuatorCommand: Not Allowed By Security"), std::string::npos)
      << said["permitted_no_write"];
  EXPECT_NE(said["permitted_no_write"].find("FaultReport: refused: create writer for FaultReport: Not Allowed By Security"), std::string::npos)
      << said["permitted_no_write"];
  const std::regex unheard("ActuatorCommand: written [1-9][0-9]*, matched readers at most 0\n"
                           "FaultReport: written [1-9][0-9]*, matched readers at most 0\n");
  for (const char* name : {"unauthenticated", "self_signed", "foreign_ca"}) {
    EXPECT_TRUE(std::regex_search(said[name], unheard)) << name << ": " << said[name];
  }
}

TEST_F(SecuredFlight, ASecuredMotorLossFlightIsTheUnsecuredOneSampleForSample) {
  make(sec_);
  ASSERT_EQ(fly("hover_motor_loss", "known"), 0);
  std::filesystem::rename(dir_ + "/out/hover_motor_loss/known", dir_ + "/open");
  ASSERT_EQ(fly("hover_motor_loss", "known", {"--security", sec_}), 0);
  const std::string secured = dir_ + "/out/hover_motor_loss/known/", open = dir_ + "/open/";
  EXPECT_EQ(read_file(secured + "summary.json"), read_file(open + "summary.json"));
  EXPECT_EQ(json_value(read_file(secured + "summary.json"), "passed"), "true");
  for (const char* topic : {"ActuatorCommand", "VehicleState", "FaultReport", "SensorData"}) {
    const std::string a = read_file(secured + "recording/" + topic + ".csv");
    EXPECT_FALSE(a.empty()) << topic;
    EXPECT_TRUE(a == read_file(open + "recording/" + topic + ".csv")) << topic << " differs between the secured and the open flight";
  }
}
