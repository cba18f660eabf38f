#include "famc/file_util.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace famc {
namespace {
namespace fs = std::filesystem;

class FileUtilTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("famc_file_util_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string Slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  static std::span<const uint8_t> Bytes(const std::string& s) {
    return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
  }
  int FileCount() const {
    return static_cast<int>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
};

TEST_F(FileUtilTest, ReadsWholeFile) {
  std::ofstream(dir_ / "a.bin", std::ios::binary) << std::string("ab\0cd", 5);
  auto bytes = ReadFileBytes(dir_ / "a.bin");
  ASSERT_TRUE(bytes.ok()) << bytes.status().ToString();
  EXPECT_EQ(bytes->size(), 5u);
  EXPECT_EQ((*bytes)[2], 0);
  EXPECT_EQ((*bytes)[4], 'd');
}

TEST_F(FileUtilTest, MissingFileIsNotFoundAndNamesIt) {
  auto bytes = ReadFileBytes(dir_ / "missing.obj");
  ASSERT_FALSE(bytes.ok());
  EXPECT_EQ(bytes.status().code(), StatusCode::kNotFound);
  EXPECT_NE(bytes.status().message().find("missing.obj"), std::string::npos);
}

TEST_F(FileUtilTest, FolderIsRejected) {
  auto bytes = ReadFileBytes(dir_);
  ASSERT_FALSE(bytes.ok());
  EXPECT_EQ(bytes.status().code(), StatusCode::kInvalidArgument);
}

TEST_F(FileUtilTest, FileAboveLimitIsRefused) {
  std::ofstream(dir_ / "big.bin") << std::string(100, 'x');
  auto bytes = ReadFileBytes(dir_ / "big.bin", 99);
  ASSERT_FALSE(bytes.ok());
  EXPECT_EQ(bytes.status().code(), StatusCode::kResourceExhausted);
}

TEST_F(FileUtilTest, UnreadableFileIsIoError) {
  // /proc/self/mem opens but cannot be sized or read from offset 0, even as root.
  fs::create_symlink("/proc/self/mem", dir_ / "unreadable.obj");
  auto bytes = ReadFileBytes(dir_ / "unreadable.obj");
  ASSERT_FALSE(bytes.ok());
  EXPECT_EQ(bytes.status().code(), StatusCode::kIoError);
  EXPECT_NE(bytes.status().message().find("unreadable.obj"), std::string::npos);
}

TEST_F(FileUtilTest, AtomicWriteCreatesFileWithoutLeftovers) {
  ASSERT_TRUE(WriteFileAtomically(dir_ / "out.txt", Bytes("hello")).ok());
  EXPECT_EQ(Slurp(dir_ / "out.txt"), "hello");
  EXPECT_EQ(FileCount(), 1);
}

TEST_F(FileUtilTest, AtomicWriteReplacesExistingFile) {
  std::ofstream(dir_ / "out.txt") << "old content";
  ASSERT_TRUE(WriteFileAtomically(dir_ / "out.txt", Bytes("new")).ok());
  EXPECT_EQ(Slurp(dir_ / "out.txt"), "new");
  EXPECT_EQ(FileCount(), 1);
}

TEST_F(FileUtilTest, StreamWriterFailureKeepsOldFileAndRemovesTemporary) {
  std::ofstream(dir_ / "out.txt") << "old content";
  Status st = WriteFileAtomically(dir_ / "out.txt", [](std::ostream& out) {
    out << "partial";
    return false;
  });
  EXPECT_EQ(st.code(), StatusCode::kIoError);
  EXPECT_EQ(Slurp(dir_ / "out.txt"), "old content");
  EXPECT_EQ(FileCount(), 1);
}

TEST_F(FileUtilTest, StreamWriterExceptionIsAnError) {
  Status st = WriteFileAtomically(dir_ / "out.txt",
                                  [](std::ostream&) -> bool { throw std::runtime_error("boom"); });
  EXPECT_FALSE(st.ok());
  EXPECT_FALSE(fs::exists(dir_ / "out.txt"));
  EXPECT_EQ(FileCount(), 0);
}

TEST_F(FileUtilTest, StreamWriterSuccessWritesContent) {
  ASSERT_TRUE(WriteFileAtomically(dir_ / "s.txt", [](std::ostream& out) {
                out << "line 1\nline 2\n";
                return true;
              }).ok());
  EXPECT_EQ(Slurp(dir_ / "s.txt"), "line 1\nline 2\n");
}

TEST_F(FileUtilTest, MissingTargetFolderIsNotFound) {
  Status st = WriteFileAtomically(dir_ / "no" / "such" / "out.txt", Bytes("x"));
  EXPECT_EQ(st.code(), StatusCode::kNotFound);
  EXPECT_NE(st.message().find("no/such"), std::string::npos);
}

TEST_F(FileUtilTest, RenameOntoFolderFailsAndLeavesNoTemporary) {
  fs::create_directories(dir_ / "taken" / "child");
  Status st = WriteFileAtomically(dir_ / "taken", Bytes("x"));
  EXPECT_EQ(st.code(), StatusCode::kIoError);
  EXPECT_TRUE(fs::is_directory(dir_ / "taken"));
  EXPECT_EQ(FileCount(), 1);
}

}  // namespace
}  // namespace famc
