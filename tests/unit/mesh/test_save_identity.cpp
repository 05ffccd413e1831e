// Saving keeps the file's identity (issue 17): through symlinks, with its mode and owner (and the
// backup's), keeping hard links, and removing the temporaries of killed saves.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mesh/atomic_file.h"
#include "support/temp_dir.h"

namespace handrig {
namespace {

namespace fs = std::filesystem;
using SaveIdentity = testing::TempDirTest;

std::string content(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct stat stat_of(const std::string& path) {
  struct stat info {};
  EXPECT_EQ(::lstat(path.c_str(), &info), 0) << path;
  return info;
}

TEST_F(SaveIdentity, WritesThroughASymlinkToItsTarget) {
  fs::create_directories(path("real"));
  const std::string target = write_text("real/rig.json", "old");
  const std::string link = path("rig.json");
  fs::create_symlink("real/rig.json", link);
  save_with_backup(link, "new");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(content(target), "new");
  EXPECT_EQ(content(target + ".bak"), "old");
  write_atomically(link, "newer");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(content(target), "newer");
}

TEST_F(SaveIdentity, KeepsTheModeAndOwnerOfTheFileAndOfItsBackup) {
  const std::string file = write_text("secret.json", "old");
  ASSERT_EQ(::chmod(file.c_str(), 0600), 0);
  const bool root = ::geteuid() == 0;
  if (root) {
    ASSERT_EQ(::chown(file.c_str(), 1234, 4321), 0);
  }
  save_with_backup(file, "new");
  for (const std::string& f : {file, file + ".bak"}) {
    const struct stat info = stat_of(f);
    EXPECT_EQ(info.st_mode & 07777, 0600u) << f;
    if (root) {
      EXPECT_EQ(info.st_uid, 1234u) << f;
      EXPECT_EQ(info.st_gid, 4321u) << f;
    }
  }
  EXPECT_EQ(content(file), "new");
  EXPECT_EQ(content(file + ".bak"), "old");
}

TEST_F(SaveIdentity, KeepsHardLinks) {
  const std::string file = write_text("a.json", "old");
  const std::string other = path("b.json");
  fs::create_hard_link(file, other);
  save_with_backup(file, "new and longer");
  EXPECT_EQ(content(other), "new and longer");
  EXPECT_EQ(stat_of(file).st_ino, stat_of(other).st_ino);
  EXPECT_EQ(stat_of(file).st_nlink, 2u);
  EXPECT_EQ(content(file + ".bak"), "old");
  write_atomically(other, "short");  // without a backup first: it makes one
  EXPECT_EQ(content(file), "short");
  EXPECT_EQ(content(other + ".bak"), "new and longer");
}

TEST_F(SaveIdentity, RemovesTheTemporariesOfKilledSavesOnly) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // gone: its temporaries are stale
  const std::string file = write_text("rig.json", "old");
  const std::string stale = write_text(".rig.json.tmp" + std::to_string(child) + "-3", "partial");
  const std::string live = write_text(".rig.json.tmp" + std::to_string(::getppid()) + "-0", "someone saving");
  const std::string other = write_text(".other.json.tmp" + std::to_string(child) + "-0", "not this file's");
  save_with_backup(file, "new");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_EQ(content(file), "new");
}

}  // namespace
}  // namespace handrig
