// SPDX-License-Identifier: MIT
// write_file_atomically: the umask decides the mode (and is never changed), threads may write
// at once, and nothing is left behind.
#include <cspace/error.hpp>
#include <cspace/scene_io.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <thread>

#include <sys/stat.h>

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

}  // namespace
}  // namespace cspace
