#include "mesh/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <optional>

#include "dffd/error.h"
#include "mesh/input_file.h"

namespace handrig {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& step, int error, bool unchanged = true) {
  throw InputError(path + ": cannot be written: " + step + " failed (" + std::strerror(error) + ")" +
                   (unchanged ? "; the file is unchanged" : ""));
}

/// What a replaced file keeps: its mode, owner and group.
struct Identity {
  mode_t mode;
  uid_t owner;
  gid_t group;
};

/// The regular file at `path` (not following a final symlink), if there is one.
std::optional<struct stat> regular_file(const std::string& path) {
  struct stat info {};
  if (::lstat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) return std::nullopt;
  return info;
}

/// Gives the open file `fd` the mode, and where allowed the owner and group, of `identity`.
void take_identity(int fd, const Identity& identity) {
  ::fchmod(fd, identity.mode & 07777);
  if (::fchown(fd, identity.owner, identity.group) != 0) (void)!::fchown(fd, static_cast<uid_t>(-1), identity.group);
  ::fchmod(fd, identity.mode & 07777);  // chown clears set-id bits
}

constexpr const char* kTemporaryMark = ".tmp";

/// `.NAME.tmp`, the start of the temporary files' names of saves of NAME.
std::string temporary_prefix(const fs::path& target) {
  std::string prefix(1, '.');  // appended piece by piece: GCC 12 warns (-Wrestrict) on "." + string
  prefix += target.filename().string();
  prefix += kTemporaryMark;
  return prefix;
}

/// Removes `.NAME.tmpPID-N` files in `folder` left by saves that were killed: their process is
/// gone, or they are more than an hour old (no save takes that long). Other files are not touched.
void remove_stale_temporaries(const fs::path& folder, const fs::path& target) {
  const std::string prefix = temporary_prefix(target);
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return;
  const pid_t self = ::getpid();
  const std::time_t now = std::time(nullptr);
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (!name.starts_with(prefix)) continue;
    const std::string rest = name.substr(prefix.size());
    const std::size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos || rest.find_first_not_of("0123456789-") != std::string::npos) continue;
    const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
    if (pid <= 0 || pid == self) continue;
    const std::string file = (folder / name).string();
    struct stat info {};
    if (::lstat(file.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) continue;
    const bool gone = ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
    if (gone || now - info.st_mtime > 3600) ::unlink(file.c_str());
  }
  ::closedir(dir);
}

/// Writes all of `bytes` to `fd`; false (errno set) on failure.
bool write_all(SaveIo& io, int fd, const std::string& bytes) {
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = io.write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

/// The file `target` (a hard-linked regular file) rewritten in place; `old_content_at` says where
/// its previous content is, for the message should this fail.
void rewrite_in_place(const std::string& target, const std::string& bytes, SaveIo& io, const std::string& old_content_at) {
  const int fd = io.open_existing(target);
  if (fd < 0) fail(target, "opening it to rewrite it in place (it has several hard links)", errno);
  const auto give_up = [&](const char* step) {
    const int error = errno;
    io.close(fd);
    throw InputError(target + ": cannot be written: " + step + " failed (" + std::strerror(error) +
                     ") while rewriting it in place (it has several hard links): it may be partly written; its "
                     "previous content is in " + old_content_at);
  };
  if (!write_all(io, fd, bytes)) give_up("writing");
  if (::ftruncate(fd, static_cast<off_t>(bytes.size())) != 0) give_up("truncating");
  if (io.fsync(fd) != 0) give_up("flushing to disk (fsync)");
  if (io.close(fd) != 0) fail(target, "closing", errno, false);
}

/// How write_file treats the file it replaces.
struct Replace {
  bool follow_links = true;  ///< write through symlinks, keep hard links
  std::optional<Identity> identity;  ///< the mode and owner to give the new file (default: the old file's)
};

void write_file(const std::string& path, const std::string& bytes, SaveIo& io, const Replace& how);

/// Saves the old content of the hard-linked file `target` as its backup, then rewrites it in place.
void keep_links(const std::string& target, const struct stat& old, const std::string& bytes, SaveIo& io, bool backed_up) {
  if (!backed_up) {
    const std::string old_bytes = read_input_file(target, static_cast<std::size_t>(-1));
    write_file(backup_path(target), old_bytes, io, {false, Identity{old.st_mode, old.st_uid, old.st_gid}});
  }
  rewrite_in_place(target, bytes, io, backup_path(target));
}

void write_file(const std::string& path, const std::string& bytes, SaveIo& io, const Replace& how) {
  static std::atomic<unsigned> counter{0};
  const fs::path target(how.follow_links ? resolve_symlinks(path) : path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  remove_stale_temporaries(folder, target);
  const std::optional<struct stat> old = regular_file(target.string());
  if (how.follow_links && old && old->st_nlink > 1) {
    keep_links(target.string(), *old, bytes, io, false);
    return;
  }
  std::optional<Identity> identity = how.identity;
  if (!identity && old) identity = Identity{old->st_mode, old->st_uid, old->st_gid};

  std::string temporary;
  int fd = -1;
  for (int attempt = 0; fd < 0; ++attempt) {
    std::string name = temporary_prefix(target);
    name += std::to_string(::getpid()) + "-" + std::to_string(counter++);
    temporary = (folder / name).string();
    fd = io.create(temporary);
    if (fd < 0 && (errno != EEXIST || attempt > 100)) fail(path, "creating a temporary file in its folder", errno);
  }
  if (identity) take_identity(fd, *identity);
  const auto give_up = [&](const char* step) {
    const int error = errno;
    io.close(fd);
    ::unlink(temporary.c_str());
    fail(path, step, error);
  };
  if (!write_all(io, fd, bytes)) give_up("writing");
  if (io.fsync(fd) != 0) give_up("flushing to disk (fsync)");
  if (io.close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    fail(path, "closing", error);
  }
  if (io.rename(temporary, target.string()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    fail(path, "renaming the temporary file over it", error);
  }
  if (io.sync_folder(folder.string()) != 0)
    throw InputError(path + ": saved, but flushing its folder to disk failed (" + std::strerror(errno) +
                     "): a crash now could still lose the change");
}

}  // namespace

int SaveIo::create(const std::string& path) { return ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666); }
int SaveIo::open_existing(const std::string& path) { return ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOFOLLOW); }
ssize_t SaveIo::write(int fd, const char* bytes, std::size_t size) { return ::write(fd, bytes, size); }
int SaveIo::fsync(int fd) { return ::fsync(fd); }
int SaveIo::close(int fd) { return ::close(fd); }
int SaveIo::rename(const std::string& from, const std::string& to) { return ::rename(from.c_str(), to.c_str()); }
int SaveIo::sync_folder(const std::string& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return -1;
  const int result = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  errno = saved;
  return result;
}

SaveIo& SaveIo::system() {
  static SaveIo io;
  return io;
}

std::string resolve_symlinks(const std::string& path) {
  fs::path at(path);
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code error;
    if (!fs::is_symlink(fs::symlink_status(at, error))) return at.string();
    const fs::path link = fs::read_symlink(at, error);
    if (error) return at.string();
    at = link.is_absolute() ? link : (at.has_parent_path() ? at.parent_path() / link : link);
  }
  throw InputError(path + ": cannot be written: its symlinks form a cycle (or a chain of more than 40)");
}

void write_atomically(const std::string& path, const std::string& bytes, SaveIo& io) { write_file(path, bytes, io, {}); }

std::string backup_path(const std::string& path) { return path + ".bak"; }

void save_with_backup(const std::string& path, const std::string& bytes, SaveIo& io) {
  const std::string target = resolve_symlinks(path);
  const std::optional<struct stat> old = regular_file(target);
  if (old) {
    std::string old_bytes;
    try {
      old_bytes = read_input_file(target, static_cast<std::size_t>(-1));
    } catch (const InputError& e) {
      throw InputError(path + ": cannot be saved: reading the previous version for " + backup_path(target) +
                       " failed (" + e.what() + "); the file is unchanged");
    }
    try {
      write_file(backup_path(target), old_bytes, io, {false, Identity{old->st_mode, old->st_uid, old->st_gid}});
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + "; " + path + " is unchanged");
    }
    if (old->st_nlink > 1) {
      keep_links(target, *old, bytes, io, true);
      return;
    }
  }
  write_file(target, bytes, io, {});
}

}  // namespace handrig
