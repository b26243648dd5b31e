// ALFA CSV reading and frame assembly on small hand-written files: malformed input names
// file and line, NaN rows are skipped and counted, out-of-order rows counted and sorted,
// frames hold the latest earlier sample and go invalid when it is stale.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "vtol/alfa/frame_assembly.hpp"
#include "vtol/alfa/manifest.hpp"
#include "vtol/alfa/topic_csv.hpp"
#include "vtol/common/errors.hpp"

namespace vtol::alfa {
namespace {

class AlfaFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("vtol_alfa_csv_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::filesystem::path dir_;
};

const char* kHeader = "%time,field.header.seq,field.commanded,field.measured\n";

TEST_F(AlfaFiles, MalformedRowNamesFileAndLine) {
  const std::string path = write("roll.csv", std::string(kHeader) + "100,1,1.0,2.0\n200,2,1.0\n");
  try {
    read_topic_csv(path, {"field.measured"});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3:"), std::string::npos) << e.what();
  }
  const std::string bad_number = write("pitch.csv", std::string(kHeader) + "100,1,1.0,2.0\n200,2,1.0,abc\n300,3,1,1\n");
  try {
    read_topic_csv(bad_number, {"field.measured"});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad_number + ":3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("field.measured"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_topic_csv(path, {"field.absent"}), InputError);
  EXPECT_THROW(read_topic_csv((dir_ / "missing.csv").string(), {}), InputError);
}

TEST_F(AlfaFiles, NanRowsAreSkippedAndCounted) {
  const std::string path = write("roll.csv", std::string(kHeader) + "100,1,1.0,2.0\n200,2,nan,3.0\n300,3,1.0,nan\n400,4,1.0,5.0\n");
  const TopicSeries s = read_topic_csv(path, {"field.commanded", "field.measured"});
  EXPECT_EQ(s.rows, 4);
  EXPECT_EQ(s.nan_skipped, 2);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.time_ns[1], 400);
  EXPECT_DOUBLE_EQ(s.values[1][1], 5.0);
  // NaN in a column nobody asked for does not drop the row.
  EXPECT_EQ(read_topic_csv(path, {"field.header.seq"}).nan_skipped, 0);
}

TEST_F(AlfaFiles, OutOfOrderRowsAreCountedAndSorted) {
  const std::string path = write("roll.csv", std::string(kHeader) + "100,1,0,1\n300,3,0,3\n200,2,0,2\n400,4,0,4\n");
  const TopicSeries s = read_topic_csv(path, {"field.measured"});
  EXPECT_EQ(s.out_of_order, 1);
  EXPECT_EQ(s.time_ns, (std::vector<std::int64_t>{100, 200, 300, 400}));
  EXPECT_EQ(s.values[0], (std::vector<double>{1, 2, 3, 4}));
}

TEST_F(AlfaFiles, FramesHoldTheLatestEarlierSampleAndMarkStaleOnes) {
  write("clock.csv", std::string(kHeader) + "1000000000,1,0,0\n1100000000,2,0,0\n1200000000,3,0,0\n3000000000,4,0,0\n");
  write("imu.csv", "%time,field.x\n1050000000,7\n1150000000,8\n1250000000,9\n");
  FrameSpec spec;
  spec.clock_topic = "clock";
  spec.max_age_s = 1.0;
  spec.signals = {{"accel", "imu", "", "field.x", 2.0}};
  const SequenceFrames f = assemble_frames(dir_.string(), spec);
  ASSERT_EQ(f.frames.size(), 4u);
  EXPECT_FALSE(f.frames[0].signals[0].valid);              // nothing received yet
  EXPECT_DOUBLE_EQ(f.frames[1].signals[0].measured, 14.0);  // 7 (at 1.05 s), scaled by 2; not 8 (later)
  EXPECT_DOUBLE_EQ(f.frames[2].signals[0].measured, 16.0);
  EXPECT_DOUBLE_EQ(f.frames[1].signals[0].commanded, 0.0);
  EXPECT_FALSE(f.frames[3].signals[0].valid);  // 1.75 s old
  EXPECT_EQ(f.stale_samples, 2);
}

TEST_F(AlfaFiles, ManifestRowsAreChecked) {
  const std::string head = "sequence,failed,codes,onset_ns,onset_s_from_first_message\n";
  const std::string good = write("m.csv", head + "a,none,,,\nb,engines,engines:1,1500,1.5\n");
  const std::vector<ManifestEntry> m = read_manifest(good);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_FALSE(m[0].onset_ns.has_value());
  EXPECT_EQ(*m[1].onset_ns, 1500);
  const std::string bad = write("bad.csv", head + "a,none,,,\nb,engines,engines:1,soon,1.5\n");
  try {
    read_manifest(bad);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad + ":3:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vtol::alfa
