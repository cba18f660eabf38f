// Atomic writes: outputs go to a temporary file in the target folder and are renamed; a failure
// injected mid-write (the streaming callback returning false or throwing after writing part of
// the content) leaves the old file intact and no temporary behind. Decode never writes over its
// input (the CLI refuses).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "famc/encoder.h"
#include "famc/file_util.h"
#include "famc/io.h"
#include "synthetic.h"
#include "test_data.h"

namespace famc {
namespace {
namespace fs = std::filesystem;

class AtomicWriteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("famc-atomic-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string Read(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  void WriteOld(const fs::path& file) { std::ofstream(file, std::ios::binary) << kOld; }
  // Names in the folder other than `keep` (leftover temporaries).
  std::vector<std::string> Others(const fs::path& keep) const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_))
      if (e.path() != keep) names.push_back(e.path().filename().string());
    return names;
  }

  static constexpr const char* kOld = "the old content, complete\n";
  fs::path dir_;
};

TEST_F(AtomicWriteTest, FailureMidWriteKeepsTheOldFile) {
  const fs::path file = dir_ / "out.obj";
  WriteOld(file);
  const Status s = WriteFileAtomically(file, [](std::ostream& out) {
    out << std::string(100000, 'x');  // half of the new content reaches the temporary
    out.flush();
    return false;  // then the writer fails
  });
  EXPECT_EQ(s.code(), StatusCode::kIoError);
  EXPECT_NE(s.message().find("out.obj"), std::string::npos) << s.ToString();
  EXPECT_EQ(Read(file), kOld);
  EXPECT_TRUE(Others(file).empty()) << Others(file).front();
}

TEST_F(AtomicWriteTest, ExceptionMidWriteKeepsTheOldFile) {
  const fs::path file = dir_ / "out.pc2";
  WriteOld(file);
  const Status s = WriteFileAtomically(file, [](std::ostream& out) -> bool {
    out << "partial";
    throw std::runtime_error("injected failure");
  });
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(Read(file), kOld);
  EXPECT_TRUE(Others(file).empty());
}

TEST_F(AtomicWriteTest, FailureMidWriteCreatesNothingWhenThereWasNoFile) {
  const fs::path file = dir_ / "new.famc";
  EXPECT_FALSE(WriteFileAtomically(file, [](std::ostream& out) {
                 out << "partial";
                 return false;
               }).ok());
  EXPECT_FALSE(fs::exists(file));
  EXPECT_TRUE(Others(file).empty());
}

TEST_F(AtomicWriteTest, SuccessReplacesTheWholeFile) {
  const fs::path file = dir_ / "out.txt";
  WriteOld(file);
  ASSERT_TRUE(WriteFileAtomically(file, [](std::ostream& out) {
                out << "new";
                return true;
              }).ok());
  EXPECT_EQ(Read(file), "new");
  EXPECT_TRUE(Others(file).empty());
}

TEST_F(AtomicWriteTest, ByteOverloadReplacesTheWholeFile) {
  const fs::path file = dir_ / "out.famc";
  WriteOld(file);
  const std::vector<uint8_t> bytes = {'a', 'b', 'c'};
  ASSERT_TRUE(WriteFileAtomically(file, bytes).ok());
  EXPECT_EQ(Read(file), "abc");
  EXPECT_TRUE(Others(file).empty());
}

TEST_F(AtomicWriteTest, MissingFolderIsAnErrorAndCreatesNothing) {
  const fs::path file = dir_ / "no-such-folder" / "out.famc";
  const std::vector<uint8_t> bytes = {1, 2, 3};
  EXPECT_EQ(WriteFileAtomically(file, bytes).code(), StatusCode::kNotFound);
  EXPECT_FALSE(fs::exists(file.parent_path()));
}

TEST_F(AtomicWriteTest, TargetThatIsAFolderIsAnErrorAndKeepsTheFolder) {
  const fs::path target = dir_ / "taken";
  fs::create_directories(target / "inside");
  const std::vector<uint8_t> bytes = {1, 2, 3};
  EXPECT_FALSE(WriteFileAtomically(target, bytes).ok());
  EXPECT_TRUE(fs::is_directory(target / "inside"));
  EXPECT_TRUE(Others(target).empty());
}

TEST_F(AtomicWriteTest, WritePc2ReplacesAnExistingCacheCompletely) {
  const Animation sheet = testing::WavySheet(4, 3, false);
  const fs::path file = dir_ / "sheet.pc2";
  WriteOld(file);
  ASSERT_TRUE(WritePc2(sheet, file).ok());
  EXPECT_EQ(fs::file_size(file), 32u + 3u * 16u * 12u);
}

TEST_F(AtomicWriteTest, WriteMeshFrameLeavesNoTemporary) {
  const Animation sheet = testing::WavySheet(4, 3, false);
  const fs::path file = dir_ / "frame.obj";
  WriteOld(file);
  ASSERT_TRUE(WriteMeshFrame(sheet, 1, file).ok());
  EXPECT_NE(Read(file), kOld);
  EXPECT_TRUE(Others(file).empty());
}

TEST_F(AtomicWriteTest, CliDecodeRefusesToWriteOverItsInput) {
  const fs::path cli = famc::testing::paths::FamcCli();
  if (!fs::exists(cli)) FAMC_SKIP_OR_FAIL("the famc CLI is not built: " << cli);
  EncoderOptions options;
  options.threads = 1;
  const auto encoded = EncodeAnimation(testing::WavySheet(4, 3, false), options);
  ASSERT_TRUE(encoded.ok());
  const fs::path input = dir_ / "in.famc";
  ASSERT_TRUE(WriteFileAtomically(input, encoded->bytes).ok());
  const std::string command = "'" + cli.string() + "' decode '" + input.string() + "' -o '" +
                              input.string() + "' > /dev/null 2>&1";
  EXPECT_NE(std::system(command.c_str()), 0);
  const auto after = ReadFileBytes(input);
  ASSERT_TRUE(after.ok());
  EXPECT_EQ(*after, encoded->bytes);
}

}  // namespace
}  // namespace famc
