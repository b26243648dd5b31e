// Restart policy reader (see restart_policy.hpp).
#include "vtol/supervision/restart_policy.hpp"

#include <algorithm>
#include <cmath>

namespace vtol::supervision {

const std::vector<std::string>& supervised_components() {
  static const std::vector<std::string> names{"recorder", "plant", "scenario", "sensing", "controller", "allocator", "identifier", "detector"};
  return names;
}

std::vector<RestartPolicy> parse_restart_policies(const ConfigNode& root) {
  root.allow_only({"components"});
  const ConfigNode components = root["components"];
  components.allow_only(supervised_components());
  std::vector<RestartPolicy> policies;
  for (const std::string& name : supervised_components()) {
    if (!components.has(name)) components.fail(name, "missing: every component of a run has a restart policy");
    const ConfigNode c = components[name];
    c.allow_only({"restart", "max_restarts", "backoff_s"});
    RestartPolicy p;
    p.component = name;
    const std::string restart = c.get_string("restart");
    if (restart == "never") {
      p.restart = Restart::kNever;
      if (c.has("max_restarts") || c.has("backoff_s")) c.fail("restart", "never takes no max_restarts or backoff_s");
    } else if (restart == "on-failure") {
      p.restart = Restart::kOnFailure;
      p.max_restarts = static_cast<int>(c.get_int_in("max_restarts", 1, 100));
      p.backoff_s = c.get_double_in("backoff_s", 0.0, 60.0);
    } else {
      c.fail("restart", "must be never or on-failure, got '" + restart + "'");
    }
    policies.push_back(p);
  }
  return policies;
}

std::vector<RestartPolicy> load_restart_policies(const std::string& path) {
  return parse_restart_policies(ConfigNode::load_file(path));
}

double backoff_before_restart_s(const RestartPolicy& policy, int n) {
  return policy.backoff_s * std::pow(2.0, std::max(0, n - 1));
}

const char* to_string(Restart r) { return r == Restart::kNever ? "never" : "on-failure"; }

}  // namespace vtol::supervision
