#pragma once
// Replacing a file so that readers, and the disk after a crash, see either the old or the new
// content, never a partial one. Mesh and rig files are saved with it.
#include <sys/types.h>

#include <cstddef>
#include <string>

namespace handrig {

/// The system calls a save goes through, one per step, so tests can make any step fail (tests run
/// as root, where a read-only folder does not stop a write). Each returns what the POSIX call
/// returns and sets errno on failure.
class SaveIo {
 public:
  virtual ~SaveIo() = default;
  /// open(path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666).
  virtual int create(const std::string& path);
  virtual ssize_t write(int fd, const char* bytes, std::size_t size);
  virtual int fsync(int fd);
  virtual int close(int fd);
  virtual int rename(const std::string& from, const std::string& to);
  /// Opens the folder and fsyncs it, so a rename in it survives a crash.
  virtual int sync_folder(const std::string& folder);

  /// The real system calls.
  static SaveIo& system();
};

/// Replaces the file at `path` with `bytes`, atomically: writes them to a new temporary file in
/// the same folder (so the rename cannot cross file systems), flushes it to disk (fsync), renames
/// it over `path`, then flushes the folder so the rename itself survives a crash.
///
/// Throws InputError naming `path` and the step that failed. When any step up to the rename fails
/// `path` is unchanged and the temporary file is removed; when only the folder flush fails the new
/// content is in place and the message says so.
void write_atomically(const std::string& path, const std::string& bytes, SaveIo& io = SaveIo::system());

/// `path` + ".bak": where save_with_backup keeps the previous version.
std::string backup_path(const std::string& path);

/// Saves `bytes` to `path` atomically and keeps the previous content of `path`, if there was a
/// file, as `PATH.bak` (itself replaced atomically, before the new content goes in). Whatever step
/// fails, `path` keeps its old content and `PATH.bak` is either its old self or the old `path`.
void save_with_backup(const std::string& path, const std::string& bytes, SaveIo& io = SaveIo::system());

}  // namespace handrig
