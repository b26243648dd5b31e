#include "vtol/common/participant.hpp"

#include <cstdlib>
#include <filesystem>

#include "vtol/common/dds_error.hpp"
#include "vtol/common/paths.hpp"

namespace vtol::bus {

int domain_from_environment() {
  const char* env = std::getenv("VTOL_DOMAIN_ID");
  if (!env || !*env) return 0;
  char* end = nullptr;
  const long id = std::strtol(env, &end, 10);
  if (*end != '\0' || id < 0 || id > 232) {
    throw ConfigError("$VTOL_DOMAIN_ID", 0, "", std::string("must be an integer 0..232, got '") + env + "'");
  }
  return static_cast<int>(id);
}

namespace {
void point_cyclone_at_config(const std::string& file) {
  if (std::getenv("CYCLONEDDS_URI")) return;  // the user's choice wins
  const std::string path = file.empty() ? config_path("config/dds/cyclonedds.xml") : file;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw ConfigError(path, 0, "", "DDS configuration file not found");
  setenv("CYCLONEDDS_URI", ("file://" + std::filesystem::absolute(path).string()).c_str(), 0);
}
}  // namespace

Participant::Participant(const BusOptions& options)
    : domain_id_(options.domain_id >= 0 ? options.domain_id : domain_from_environment()),
      catalog_(QosCatalog::load(options.qos_file.empty() ? config_path("config/qos.yaml") : options.qos_file)) {
  point_cyclone_at_config(options.dds_config_file);
  participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain_id_), nullptr, nullptr);
  const char* security = std::getenv("VTOL_SECURITY");
  if (participant_ < 0 && security && *security) {
    // Cyclone has logged its reason (a file not found, a certificate that does not verify,
    // a permissions document of another subject or CA): a bad input, not a crash.
    throw ConfigError(security, 0, "", "DDS Security refused to create the participant in domain " + std::to_string(domain_id_) +
                                           " (" + dds_strretcode(participant_) + "; Cyclone's reason is logged above)");
  }
  check(participant_, "create participant in domain " + std::to_string(domain_id_));
}

Participant::~Participant() { dds_delete(participant_); }

dds_entity_t Participant::topic(const std::string& name, const dds_topic_descriptor_t* descriptor,
                                const char* type_name) {
  const TopicEntry& entry = catalog_.topic(name);
  if (entry.type != type_name) {
    throw ConfigError(catalog_.source(), 0, "topics." + name + ".type",
                      "topic has type '" + entry.type + "' but the code uses '" + type_name + "'");
  }
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = topics_.find(name);
  if (it != topics_.end()) return it->second;
  const QosPtr qos = make_qos(catalog_.profile(entry.profile));
  const dds_entity_t t = check(dds_create_topic(participant_, descriptor, name.c_str(), qos.get(), nullptr),
                               "create topic " + name);
  topics_[name] = t;
  return t;
}

}  // namespace vtol::bus
