// Test support for the main job's tests: run deploy/run.sh as a child process, read what it
// wrote (summary.json values, recorded topics).
#pragma once

#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "vtol/testing/child_process.hpp"

namespace vtol::testing {

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A top-level JSON value of summary.json as text (the files are flat and ours).
inline std::string json_value(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\": ([^,\\n}]+)");
  std::smatch m;
  return std::regex_search(json, m, re) ? m[1].str() : "";
}

// What a main-job test runs in: a DDS domain of its own and a fresh output directory
// (TempDir()/NAME_PID), removed afterwards.
class MainJobRun {
 public:
  explicit MainJobRun(const std::string& name)
      : out(::testing::TempDir() + "/" + name + "_" + std::to_string(getpid())) {
    isolate_dds_domain();
    std::filesystem::remove_all(out);
  }
  ~MainJobRun() { std::filesystem::remove_all(out); }
  MainJobRun(const MainJobRun&) = delete;
  MainJobRun& operator=(const MainJobRun&) = delete;
  const std::string out;
};

// Runs `deploy/run.sh SCENARIO --knowledge KNOWLEDGE --out OUT EXTRA...` from the source
// tree with this build's executables, echoing its output and passing each line to
// `on_line` (with the job, e.g. to signal it); returns its exit code (-1 when it did not end
// in time).
inline int run_main_job(const std::string& scenario, const std::string& knowledge, const std::string& out,
                        const std::vector<std::string>& extra = {},
                        const std::function<void(const std::string&, ChildProcess&)>& on_line = {}) {
  using namespace std::chrono_literals;
  const std::string bin_dir = VTOL_BIN_DIR;
  const std::string build_dir = bin_dir.substr(0, bin_dir.rfind('/'));
  std::vector<std::string> argv{"/bin/bash", "deploy/run.sh", scenario, "--knowledge", knowledge, "--out", out};
  argv.insert(argv.end(), extra.begin(), extra.end());
  ChildProcess job(argv, {"BUILD_DIR=" + build_dir});
  while (auto line = job.read_line(600s)) {
    std::printf("%s\n", line->c_str());
    if (on_line) on_line(*line, job);
  }
  const auto rc = job.wait(30s);
  return rc ? *rc : -1;
}

// The pids of every process running `binary` (every process, with "") on this test's DDS
// domain, found by its environment, so parallel tests on other domains are not touched.
inline std::vector<int> pids_on_my_domain(const std::string& binary) {
  const std::string domain = std::string("VTOL_DOMAIN_ID=") + std::getenv("VTOL_DOMAIN_ID");
  std::vector<int> pids;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string pid = entry.path().filename();
    if (pid.find_first_not_of("0123456789") != std::string::npos || std::stoi(pid) == getpid()) continue;
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink(entry.path() / "exe", ec);
    if (ec || (!binary.empty() && exe.filename() != binary)) continue;
    const std::string env = read_file(entry.path() / "environ");
    std::string var;
    bool mine = false;
    for (std::istringstream vars(env); std::getline(vars, var, '\0');) mine = mine || var == domain;
    if (mine) pids.push_back(std::stoi(pid));
  }
  return pids;
}

// Kills with SIGKILL every process running `binary` on this test's DDS domain. Returns how many.
inline int kill_on_my_domain(const std::string& binary) {
  int killed = 0;
  for (int pid : pids_on_my_domain(binary)) killed += ::kill(pid, SIGKILL) == 0 ? 1 : 0;
  return killed;
}

// The actuator commands a recording holds, by step (the first sample of each step: a
// repeated step is answered with the same command).
inline std::map<long long, std::vector<double>> recorded_commands(const std::string& csv_path) {
  std::map<long long, std::vector<double>> by_step;
  std::istringstream in(read_file(csv_path));
  std::string line;
  std::getline(in, line);  // header.step,header.stamp_ns,header.source,count,command[0],...
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() < 4) continue;
    const long long step = std::stoll(cells[0]);
    const int count = std::stoi(cells[3]);
    if (by_step.count(step) || static_cast<int>(cells.size()) < 4 + count) continue;
    std::vector<double> command;
    for (int i = 0; i < count; ++i) command.push_back(std::stod(cells[4 + static_cast<std::size_t>(i)]));
    by_step.emplace(step, std::move(command));
  }
  return by_step;
}

}  // namespace vtol::testing
