// tools/matrix.sh, the coverage matrix, on two of its cases: the runs go through GNU
// parallel and the in-process loop, and matrix.md / matrix.json / matrix.csv have one
// well-formed row per run, with the case's actuator, kind, value, phase and mode and the
// judge's verdict; the identified run says what the identifier named. Bad options exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "main_job_support.hpp"

namespace {

using namespace std::chrono_literals;
using vtol::testing::ChildProcess;
using vtol::testing::read_file;

int run_matrix(const std::vector<std::string>& args) {
  const std::string bin_dir = VTOL_BIN_DIR;
  std::vector<std::string> argv{"/bin/bash", "tools/matrix.sh"};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess job(argv, {"BUILD_DIR=" + bin_dir.substr(0, bin_dir.rfind('/')), "MATRIX_NICE=0"});
  while (auto line = job.read_line(280s)) std::printf("%s\n", line->c_str());
  const auto rc = job.wait(30s);
  return rc ? *rc : -1;
}

// The cells of the markdown table rows that are not the header or its rule.
std::vector<std::vector<std::string>> table_rows(const std::string& markdown, const std::string& first_header) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(markdown);
  bool in_table = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| " + first_header + " |", 0) == 0) {
      in_table = true;
      continue;
    }
    if (!in_table || line.rfind("|---", 0) == 0) continue;
    if (line.empty() || line[0] != '|') break;
    std::vector<std::string> cells;
    std::stringstream cells_in(line.substr(1));
    for (std::string c; std::getline(cells_in, c, '|');) cells.push_back(std::regex_replace(c, std::regex("^ +| +$"), ""));
    rows.push_back(cells);
  }
  return rows;
}

TEST(MatrixTool, TwoCasesGiveTwoWellFormedRowsInEveryOutput) {
  const std::string out = std::filesystem::temp_directory_path() / ("vtol-matrix-test-" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  // The motor lost in hover, unaware (crashes ~2 s after the onset, which ends the run) and
  // identified (30 s of flight): the two cheapest runs that still cover a crash row and a
  // row with reports.
  const int rc = run_matrix({"--jobs", "2", "--out", out, "--filter",
                             "^hover_rotor_front_right_loss0/(unaware|identified)/seed0$"});
  ASSERT_EQ(rc, 0);

  const auto rows = table_rows(read_file(out + "/matrix.md"), "actuator");
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), 15u);  // actuator ... failed criteria
    EXPECT_EQ(r[0], "rotor_front_right");
    EXPECT_EQ(r[1], "loss");
    EXPECT_EQ(std::stod(r[2]), 0.0);
    EXPECT_EQ(r[3], "hover");
    EXPECT_TRUE(r[6] == "yes" || r[6] == "no") << "pass: " << r[6];
    EXPECT_TRUE(r[7] == "yes" || r[7] == "no") << "crash: " << r[7];
    EXPECT_GE(std::stod(r[8]), 0.0);  // max attitude error, deg
    EXPECT_LE(std::stod(r[8]), 180.0);
  }
  // In the order generated: known, unaware, identified, identified_nofb.
  EXPECT_EQ(rows[0][4], "unaware");
  EXPECT_EQ(rows[0][6], "no");
  EXPECT_EQ(rows[0][7], "yes");  // docs/SCENARIOS.md: on the ground 1.8 s after the failure
  EXPECT_EQ(rows[0][13], "-");   // an unaware run judges no identification
  EXPECT_EQ(rows[0][14].rfind("crashed at ", 0), 0u) << rows[0][14];
  EXPECT_EQ(rows[1][4], "identified");
  EXPECT_EQ(rows[1][6], "yes");
  // A stopped motor in hover is named within a fraction of a second.
  EXPECT_EQ(rows[1][12].rfind("rotor_front_right loss", 0), 0u) << rows[1][12];
  EXPECT_LT(std::stod(rows[1][11]), 1.0);
  EXPECT_EQ(rows[1][13], "yes");

  const std::string json = read_file(out + "/matrix.json");
  const std::regex row_re("\\{\\s*\"case\": \"hover_rotor_front_right_loss0\"");
  EXPECT_EQ(std::distance(std::sregex_iterator(json.begin(), json.end(), row_re), std::sregex_iterator()), 2);
  for (const char* key : {"\"passed\": ", "\"crashed\": ", "\"max_attitude_error_deg\": ", "\"recovery_time_s\": ",
                          "\"identification_delay_s\": ", "\"named\": "}) {
    const std::string k(key);
    std::size_t count = 0;
    for (std::size_t at = json.find(k); at != std::string::npos; at = json.find(k, at + 1)) ++count;
    EXPECT_EQ(count, 2u) << key;
  }
  EXPECT_EQ(json.find("\"passed\": \"error\""), std::string::npos);

  std::istringstream csv(read_file(out + "/matrix.csv"));
  std::vector<std::string> lines;
  for (std::string l; std::getline(csv, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 3u);  // header + 2
  EXPECT_EQ(lines[0].rfind("case,actuator,group,kind,value,phase,mode", 0), 0u) << lines[0];
  EXPECT_TRUE(std::filesystem::file_size(out + "/matrix.png") > 1000);
  std::filesystem::remove_all(out);
}

// The lock angles: 45 % of the way from the phase's trim to each stop (tools/matrix.py),
// checked on the generated sim files without flying them.
TEST(MatrixTool, LockAnglesAreFortyFivePercentOfTheTravelFromTrimTowardsEachStop) {
  const std::string out = std::filesystem::temp_directory_path() / ("vtol-matrix-locks-" + std::to_string(::getpid()));
  ChildProcess gen({"/usr/bin/python3", "tools/matrix.py", "generate", "--out", out, "--filter",
                    "^(hover|cruise)_tilt_front_right_lock(hi|lo)/known/"});
  while (gen.read_line(60s)) {
  }
  ASSERT_EQ(gen.wait(30s).value_or(-1), 0);
  const auto angle = [&](const std::string& c) {
    std::smatch m;
    const std::string text = read_file(out + "/cases/" + c + ".sim.yaml");
    return std::regex_search(text, m, std::regex("angle_rad: (-?[0-9.]+)")) ? std::stod(m[1]) : 1e9;
  };
  const double lo = -0.349, hi = 1.745, cruise = 1.5708;  // config/vehicle, config/control
  EXPECT_NEAR(angle("hover_tilt_front_right_lockhi"), 0.45 * hi, 1e-3);
  EXPECT_NEAR(angle("hover_tilt_front_right_locklo"), 0.45 * lo, 1e-3);
  EXPECT_NEAR(angle("cruise_tilt_front_right_lockhi"), cruise + 0.45 * (hi - cruise), 1e-3);
  EXPECT_NEAR(angle("cruise_tilt_front_right_locklo"), cruise + 0.45 * (lo - cruise), 1e-3);
  std::filesystem::remove_all(out);
}

TEST(MatrixTool, BadOptionsAndAnEmptySelectionExitTwo) {
  const std::string out = std::filesystem::temp_directory_path() / ("vtol-matrix-bad-" + std::to_string(::getpid()));
  EXPECT_EQ(run_matrix({"--out", out, "--jobs", "0"}), 2);
  EXPECT_EQ(run_matrix({"--out", out, "--modes", "known,guessed"}), 2);
  EXPECT_EQ(run_matrix({"--out", out, "--no-such-flag"}), 2);
  EXPECT_EQ(run_matrix({"--out", out, "--filter", "^no_such_case/"}), 2);
  EXPECT_FALSE(std::filesystem::exists(out + "/matrix.md"));
  std::filesystem::remove_all(out);
}

}  // namespace
