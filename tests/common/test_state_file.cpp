// StateFile: every version reads back whole (a shorter one after a longer one too), also
// when the writing process is killed at any moment, and a text beyond a page still does.
// KeptState: what a restarted component finds, once, and what it does with a file of no use.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

#include "vtol/common/config.hpp"
#include "vtol/common/kept_state.hpp"
#include "vtol/common/log.hpp"
#include "vtol/common/state_file.hpp"

namespace vtol {
namespace {

std::string temporary_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".yaml")).string();
}

// Version n: its number twice and a payload whose length changes with n (5 to 1500 bytes).
std::string version(long n) {
  return "version: " + std::to_string(n) + "\npayload: " + std::string(static_cast<std::size_t>(5 + (n * 37) % 1500), 'a') +
         "\ncheck: " + std::to_string(n) + "\n";
}

TEST(StateFile, AShorterVersionAfterALongerOneReadsBackAlone) {
  const std::string path = temporary_path("state_file_short");
  {
    StateFile file(path);
    file.write(version(40));  // 1485 bytes of payload
    file.write(version(1));   // 42
  }
  const ConfigNode root = ConfigNode::load_file(path);
  EXPECT_EQ(root.get_int("version"), 1);
  EXPECT_EQ(root.get_int("check"), 1);
  EXPECT_EQ(root.get_string("payload").size(), 42u);
  std::filesystem::remove(path);
}

TEST(StateFile, ATextBeyondAPageReadsBackWhole) {
  const std::string path = temporary_path("state_file_long");
  {
    StateFile file(path);
    file.write(version(3));
    file.write("payload: " + std::string(6000, 'b') + "\n");
    file.write(version(2));  // shorter again, in place after the replacement
  }
  const ConfigNode root = ConfigNode::load_file(path);
  EXPECT_EQ(root.get_int("version"), 2);
  EXPECT_EQ(root.get_int("check"), 2);
  std::filesystem::remove(path);
}

TEST(StateFile, KilledWhileWritingItLeavesAWholeVersion) {
  const std::string path = temporary_path("state_file_kill");
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> delay_us(200, 3000);
  for (int round = 0; round < 60; ++round) {
    std::filesystem::remove(path);
    int first_written[2];
    ASSERT_EQ(::pipe(first_written), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      StateFile file(path);
      file.write(version(0));
      (void)!::write(first_written[1], "0", 1);
      for (long n = 1;; ++n) file.write(version(n));
    }
    char seen = 0;
    ASSERT_EQ(::read(first_written[0], &seen, 1), 1);
    ::close(first_written[0]);
    ::close(first_written[1]);
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    const ConfigNode root = ConfigNode::load_file(path);
    const long n = root.get_int("version");
    EXPECT_EQ(root.get_int("check"), n) << "round " << round;
    EXPECT_EQ(root.get_string("payload").size(), static_cast<std::size_t>(5 + (n * 37) % 1500)) << "round " << round;
  }
  std::filesystem::remove(path);
}

struct Kept {
  double time_s = 0.0;
  long value = 0;
};

Kept parse_kept(const ConfigNode& root) {
  root.allow_only({"time_s", "value"});
  return {root.get_double("time_s"), root.get_int("value")};
}

// What a component at its first step (plant time `time_s`) takes from `text` in its file,
// and what it logged.
std::optional<Kept> take_from(const std::string& text, double time_s, std::string& logged) {
  const std::string path = temporary_path("kept_state");
  std::filesystem::remove(path);
  StateFile(path).write(text);  // "" leaves the file empty
  KeptState<Kept> kept(path, parse_kept);
  ::testing::internal::CaptureStderr();
  std::optional<Kept> state = kept.take(time_s, Log("test"), "starting afresh");
  const std::optional<Kept> again = kept.take(time_s, Log("test"), "starting afresh");
  logged = ::testing::internal::GetCapturedStderr();
  EXPECT_FALSE(again.has_value()) << "handed over twice";
  std::filesystem::remove(path);
  return state;
}

TEST(KeptState, ARestartedComponentTakesWhatItsPredecessorKeptOnce) {
  std::string logged;
  const std::optional<Kept> k = take_from("time_s: 10.0\nvalue: 7\n", 10.5, logged);
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(k->value, 7);
  EXPECT_EQ(logged, "");
}

TEST(KeptState, AnEmptyFileAnEarlierRunsAndAnUnreadableOneAreNotTakenAndTheLastTwoLogged) {
  std::string logged;
  // Killed before its first version: an empty file, nothing kept, nothing to say.
  EXPECT_FALSE(take_from("", 10.0, logged).has_value());
  EXPECT_EQ(logged, "");
  // Of a later plant time than this first step: an earlier run's.
  EXPECT_FALSE(take_from("time_s: 30.0\nvalue: 7\n", 0.0, logged).has_value());
  EXPECT_NE(logged.find("an earlier run's; starting afresh"), std::string::npos) << logged;
  // Unreadable: logged with the field, and the component starts anyway (a ConfigError here
  // made every restart of the identifier exit 2 until its restarts were used up).
  EXPECT_FALSE(take_from("time_s: 1.0\nvalue: seven\n", 10.0, logged).has_value());
  EXPECT_NE(logged.find("kept state unreadable"), std::string::npos) << logged;
  EXPECT_NE(logged.find("value"), std::string::npos) << logged;
}

TEST(StateFile, AFileThatCannotBeOpenedIsAnErrorNamingIt) {
  try {
    StateFile file("/nonexistent_directory/state.yaml");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_directory/state.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vtol
