// SPDX-License-Identifier: MIT
// write_file_atomically: the umask decides the mode (and is never changed), threads may write
// at once, and nothing is left behind.
#include <cspace/error.hpp>
#include <cspace/scene_io.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include <sys/stat.h>
#include <unistd.h>

namespace cspace {
namespace {

std::filesystem::path fresh_folder(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / ("cspace_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(WriteFile, TheUmaskDecidesTheModeAndStaysAsItWas) {
  const std::filesystem::path dir = fresh_folder("umask");
  const mode_t before = ::umask(027);
  const std::string path = (dir / "a.txt").string();
  write_file_atomically(path, "hello\n");
  const mode_t during = ::umask(before);  // reading it means setting it: put the old one back
  EXPECT_EQ(during, 027u) << "the library changed the umask";
  struct stat info {};
  ASSERT_EQ(::stat(path.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0640u);
  EXPECT_EQ(read_text_file(path), "hello\n");
}

TEST(WriteFile, ThreadsWriteAtOnceAndLeaveNoTemporaryFiles) {
  const std::filesystem::path dir = fresh_folder("threads");
  auto writer = [&](int id) {
    for (int k = 0; k < 50; ++k) {
      // Both threads also replace one shared file, over and over.
      write_file_atomically((dir / ("shared.txt")).string(), "writer " + std::to_string(id) + "\n");
      write_file_atomically((dir / ("f" + std::to_string(id) + "-" + std::to_string(k) + ".txt")).string(),
                            std::to_string(k) + "\n");
    }
  };
  std::thread other(writer, 1);
  writer(0);
  other.join();
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(entry.path().filename().string().rfind(".", 0), std::string::npos) << "left behind: " << entry.path();
  }
  EXPECT_EQ(files, 101u);
  EXPECT_EQ(read_text_file((dir / "f1-49.txt").string()), "49\n");
  const std::string shared = read_text_file((dir / "shared.txt").string());
  EXPECT_TRUE(shared == "writer 0\n" || shared == "writer 1\n") << shared;  // whole, never mixed
  EXPECT_THROW(write_file_atomically((dir / "no-such-folder" / "x.txt").string(), "x"), Error);
}

TEST(WriteFile, ExistingFilesLinksDevicesAndLongNames) {
  namespace fs = std::filesystem;
  const fs::path dir = fresh_folder("kinds");
  // An existing file keeps its permissions.
  const std::string secret = (dir / "secret.txt").string();
  write_file_atomically(secret, "one\n");
  ASSERT_EQ(::chmod(secret.c_str(), 0600), 0);
  write_file_atomically(secret, "two\n");
  struct stat info {};
  ASSERT_EQ(::stat(secret.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0600u);
  EXPECT_EQ(read_text_file(secret), "two\n");
  // A read-only file is refused (root may write anything, so only checked for other users).
  if (::geteuid() != 0) {
    ASSERT_EQ(::chmod(secret.c_str(), 0444), 0);
    EXPECT_THROW(write_file_atomically(secret, "three\n"), Error);
    EXPECT_EQ(read_text_file(secret), "two\n");
  }
  // A symbolic link is followed: the link stays, the file it names changes.
  const fs::path real = dir / "real.scene", link = dir / "link.scene";
  write_file_atomically(real.string(), "old\n");
  fs::create_symlink(real.filename(), link);
  write_file_atomically(link.string(), "new\n");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(read_text_file(real.string()), "new\n");
  // A device is written in place, not replaced by a regular file.
  write_file_atomically("/dev/null", "discarded\n");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // A name as long as names go: the temporary file's name does not grow with it.
  const std::string long_name = (dir / (std::string(245, 'a') + ".scene")).string();
  write_file_atomically(long_name, "x\n");
  EXPECT_EQ(read_text_file(long_name), "x\n");
  EXPECT_THROW(write_file_atomically(dir.string(), "x"), Error);  // a folder
}

TEST(WriteFile, SeveralFilesAreWrittenAllOrNone) {
  namespace fs = std::filesystem;
  const fs::path dir = fresh_folder("batch");
  const std::string a = (dir / "a.svg").string(), b = (dir / "missing" / "b.wkt").string();
  EXPECT_THROW(write_files_atomically({{a, "first"}, {b, "second"}}), Error);
  EXPECT_FALSE(fs::exists(a));  // the first was not written either
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0);  // no temporary left
  write_files_atomically({{a, "first"}, {(dir / "c.wkt").string(), "second"}});
  EXPECT_EQ(read_text_file(a), "first");
  EXPECT_EQ(read_text_file((dir / "c.wkt").string()), "second");
}

}  // namespace
}  // namespace cspace
