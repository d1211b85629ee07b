// core/files: regular-file inputs that never block, bounded reads, atomic outputs, sameFile.
#include "core/files.h"

#include <gtest/gtest.h>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"

namespace quatview {
namespace {

// A fresh folder of this test's own.
std::string folder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string path = std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/files_" + info->name();
  std::system(("rm -rf '" + path + "'").c_str());
  ::mkdir(path.c_str(), 0755);
  return path;
}

void put(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string get(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::string> entries(const std::string& path) {
  std::vector<std::string> names;
  DIR* dir = opendir(path.c_str());
  while (const dirent* e = dir ? readdir(dir) : nullptr)
    if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") names.emplace_back(e->d_name);
  if (dir) closedir(dir);
  return names;
}

std::string openError(const std::string& path) {
  try {
    ::close(openRegularFile(path));
  } catch (const InputError& e) {
    return e.reason();
  }
  return "(no error)";
}

TEST(OpenRegularFile, RefusesWhatIsNotARegularFileWithoutOpeningIt) {
  const std::string d = folder();
  ASSERT_EQ(::mkfifo((d + "/fifo").c_str(), 0600), 0);
  EXPECT_EQ(openError(d + "/fifo"), "cannot open: a FIFO");  // returns at once: a FIFO is never opened
  EXPECT_EQ(openError(d), "cannot open: a directory");
  EXPECT_EQ(openError("/dev/null"), "cannot open: a character device");
  EXPECT_EQ(openError(d + "/missing"), "cannot open: No such file or directory");
  put(d + "/file", "abc");
  EXPECT_EQ(openError(d + "/file"), "(no error)");
  ASSERT_EQ(::symlink("fifo", (d + "/link").c_str()), 0);
  EXPECT_EQ(openError(d + "/link"), "cannot open: a FIFO");  // followed, then refused
  std::FILE* stream = openRegularFileStream(d + "/file");
  char text[4] = {};
  EXPECT_EQ(std::fread(text, 1, 3, stream), 3u);
  EXPECT_STREQ(text, "abc");
  std::fclose(stream);
}

TEST(ReadRegularFile, SizeLimitIsCheckedBeforeReading) {
  const std::string d = folder();
  put(d + "/ten", "0123456789");
  EXPECT_EQ(readRegularFile(d + "/ten", 10), "0123456789");
  try {
    readRegularFile(d + "/ten", 9, "--limit file-bytes");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.reason(), "has 10 bytes, more than the limit of 9 (--limit file-bytes)");
  }
}

TEST(AtomicFile, ReplacesOnlyWhenCommitted) {
  const std::string d = folder();
  put(d + "/out", "old");
  ASSERT_EQ(::chmod((d + "/out").c_str(), 0640), 0);
  {
    AtomicFile file(d + "/out");
    std::fputs("new", file.stream());
    EXPECT_EQ(get(d + "/out"), "old");  // not yet
    EXPECT_EQ(entries(d).size(), 2u);   // the target and the temporary beside it
    EXPECT_EQ(file.tempPath().rfind(d + "/.out.", 0), 0u);
    file.commit();
  }
  EXPECT_EQ(get(d + "/out"), "new");
  EXPECT_EQ(entries(d), std::vector<std::string>{"out"});
  struct stat status {};
  ASSERT_EQ(::stat((d + "/out").c_str(), &status), 0);
  EXPECT_EQ(status.st_mode & 0777, 0640u);  // the target's mode is kept
  {
    AtomicFile file(d + "/out");
    std::fputs("abandoned", file.stream());
  }  // destroyed without commit: an exception or a failed write
  EXPECT_EQ(get(d + "/out"), "new");
  EXPECT_EQ(entries(d), std::vector<std::string>{"out"});  // only the temporary was removed
}

TEST(AtomicFile, NewFilesGetTheUmaskMode) {
  const std::string d = folder();
  const mode_t old = ::umask(027);
  writeFileAtomically(d + "/fresh", "x");
  ::umask(old);
  struct stat status {};
  ASSERT_EQ(::stat((d + "/fresh").c_str(), &status), 0);
  EXPECT_EQ(status.st_mode & 0777, 0640u);
}

TEST(AtomicFile, AFailedWriteKeepsTheOldFileAndRemovesTheTemporary) {
  const std::string d = folder();
  put(d + "/out", "old");
  try {
    AtomicFile file(d + "/out");
    // A stream whose writes fail: the descriptor is made read-only under it.
    const int readOnly = ::open((d + "/out").c_str(), O_RDONLY);
    ASSERT_GE(::dup2(readOnly, ::fileno(file.stream())), 0);
    ::close(readOnly);
    std::fputs("new", file.stream());
    file.commit();
    ADD_FAILURE() << "no error";
  } catch (const SystemError& e) {
    EXPECT_NE(std::string(e.what()).find("/out: write failed: "), std::string::npos) << e.what();
  }
  EXPECT_EQ(get(d + "/out"), "old");
  EXPECT_EQ(entries(d), std::vector<std::string>{"out"});
}

TEST(AtomicFile, RefusesTargetsThatAreNotRegularFilesAndKeepsThem) {
  const std::string d = folder();
  ASSERT_EQ(::mkfifo((d + "/fifo").c_str(), 0600), 0);
  ::mkdir((d + "/dir").c_str(), 0755);
  for (const std::string& target : {d + "/fifo", d + "/dir", std::string("/dev/full")}) {
    try {
      AtomicFile file(target);
      ADD_FAILURE() << target;
    } catch (const InputError& e) {
      EXPECT_EQ(e.path(), target);
      EXPECT_EQ(e.reason().rfind("cannot write: it exists and is a", 0), 0u) << e.reason();
    }
  }
  struct stat status {};
  ASSERT_EQ(::lstat((d + "/fifo").c_str(), &status), 0);
  EXPECT_TRUE(S_ISFIFO(status.st_mode));
  ASSERT_EQ(::lstat("/dev/full", &status), 0);
  EXPECT_TRUE(S_ISCHR(status.st_mode));
  EXPECT_EQ(entries(d).size(), 2u);  // no temporary
  EXPECT_THROW(AtomicFile(d + "/missing/out"), InputError);
  EXPECT_THROW(requireOutputPath(d + "/fifo"), InputError);
  EXPECT_THROW(requireOutputPath(d + "/missing/out"), InputError);
  EXPECT_NO_THROW(requireOutputPath(d + "/new"));
}

TEST(SameFile, ResolvesSymlinksAndDotSlash) {
  const std::string d = folder();
  put(d + "/a", "a");
  put(d + "/b", "b");
  ASSERT_EQ(::symlink("a", (d + "/link").c_str()), 0);
  EXPECT_TRUE(sameFile(d + "/a", d + "/./a"));
  EXPECT_TRUE(sameFile(d + "/a", d + "/link"));
  EXPECT_TRUE(sameFile(d + "/a", d + "/../files_ResolvesSymlinksAndDotSlash/a"));
  EXPECT_FALSE(sameFile(d + "/a", d + "/b"));
  ASSERT_EQ(::link((d + "/b").c_str(), (d + "/hard").c_str()), 0);
  EXPECT_TRUE(sameFile(d + "/b", d + "/hard"));
  // Neither exists yet: the same absolute path once the folder is resolved.
  EXPECT_TRUE(sameFile(d + "/new", d + "/./new"));
  EXPECT_FALSE(sameFile(d + "/new", d + "/other"));
  ASSERT_EQ(::chdir(d.c_str()), 0);
  EXPECT_TRUE(sameFile("a", "./a"));
  EXPECT_TRUE(sameFile("new.png", d + "/new.png"));
}

}  // namespace
}  // namespace quatview
