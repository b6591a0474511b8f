#include "inkshape/util/text_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace inkshape::util {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("inkshape_atomic_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(AtomicFile, ReplacesTheWholeFile) {
  const auto p = dir_ / "scene.obj";
  ASSERT_TRUE(write_file_atomic(p.string(), "old content that is longer"));
  ASSERT_TRUE(write_file_atomic(p.string(), "new"));
  EXPECT_EQ(slurp(p), "new");
  // No temporary file left behind.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), {}), 1);
}

TEST_F(AtomicFile, AFailureLeavesTheOldFileAndNoLitter) {
  const auto blocked = dir_ / "blocked";
  std::filesystem::create_directories(blocked / "inside");  // a non-empty directory where the file should go
  const Expected<void> s = write_file_atomic(blocked.string(), "data");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("blocked"), std::string::npos) << s.error().message;
  EXPECT_TRUE(std::filesystem::is_directory(blocked));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), {}), 1);

  const Expected<void> missing = write_file_atomic((dir_ / "no" / "such" / "dir.obj").string(), "x");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("No such file"), std::string::npos) << missing.error().message;
}

TEST_F(AtomicFile, AFullDiskIsAnErrorNotATruncatedFile) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  // /dev/full cannot hold the temporary file's folder, but writing to it fails like a full disk:
  // check the write path through a symlink named as the temporary file would be.
  const auto target = dir_ / "model.glb";
  ASSERT_TRUE(write_file_atomic(target.string(), "previous"));
  std::filesystem::create_symlink("/dev/full", target.string() + ".tmp." + std::to_string(::getpid()));
  const Expected<void> s = write_file_atomic(target.string(), std::string(1 << 16, 'x'));
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("No space"), std::string::npos) << s.error().message;
  EXPECT_EQ(slurp(target), "previous");
}

TEST_F(AtomicFile, ReadsBackWhatItWroteAndNamesMissingFiles) {
  const std::string path = (dir_ / "round.txt").string();
  ASSERT_TRUE(write_file_atomic(path, std::string("a\0b\n", 4)));
  auto back = read_text_file(path);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(*back, std::string("a\0b\n", 4));
  auto missing = read_text_file((dir_ / "nope.txt").string());
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("nope.txt"), std::string::npos);
}

}  // namespace
}  // namespace inkshape::util
