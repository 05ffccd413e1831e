#pragma once
// Replacing a file so that readers, and the disk after a crash, see either the old or the new
// content, never a partial one. Mesh and rig files are saved with it. A save keeps the file's
// identity: it writes through symlinks to their target, keeps the file's mode and (where the
// saver may, as root) its owner and group, keeps hard links (see write_atomically), and removes
// the temporary files a killed save of the same file left behind.
#include <sys/types.h>

#include <cstddef>
#include <string>

#include "dffd/error.h"

namespace handrig {

/// The system calls a save goes through, one per step, so tests can make any step fail (tests run
/// as root, where a read-only folder does not stop a write). Each returns what the POSIX call
/// returns and sets errno on failure.
class SaveIo {
 public:
  virtual ~SaveIo() = default;
  /// open(path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666).
  virtual int create(const std::string& path);
  /// open(path, O_WRONLY | O_CLOEXEC): an existing file rewritten in place (it has hard links).
  virtual int open_existing(const std::string& path);
  virtual ssize_t write(int fd, const char* bytes, std::size_t size);
  virtual int fsync(int fd);
  virtual int close(int fd);
  virtual int rename(const std::string& from, const std::string& to);
  /// Opens the folder and fsyncs it, so a rename in it survives a crash.
  virtual int sync_folder(const std::string& folder);

  /// The real system calls.
  static SaveIo& system();
};

/// Replaces the file at `path` with `bytes`, atomically: writes them to a new temporary file
/// `.NAME.tmpPID-N` in the same folder (so the rename cannot cross file systems), gives it the
/// old file's mode, owner and group (the owner only where allowed: as root), flushes it to disk
/// (fsync), renames it over the file, then flushes the folder so the rename itself survives a
/// crash. A new file gets mode 0666 less the umask.
///
/// - `path` a symlink (or a chain of them): the file it leads to is replaced; the link stays.
/// - The file has several hard links: it is rewritten in place, so that every link sees the new
///   content, after its previous content is saved as `PATH.bak` (save_with_backup's backup): that
///   write is not atomic, and should it fail the message says where the old content is.
/// - Temporary files of earlier saves of this file whose process is gone (or that are more than
///   an hour old) are removed first.
///
/// Throws InputError naming `path` and the step that failed. When any step up to the rename fails
/// `path` is unchanged and the temporary file is removed; when only the folder flush fails the new
/// content is in place and the message says so.
void write_atomically(const std::string& path, const std::string& bytes, SaveIo& io = SaveIo::system());

/// `text()`, the content to save at `path`; an InputError it throws (bad input such as a name that
/// cannot be written) is given the file's name: "PATH: cannot be saved: ...".
template <class Text>
std::string text_to_save(const std::string& path, Text text);

/// The file `path` leads to through symlinks (relative links resolved against their own folder),
/// or `path` itself when it is not a symlink; the result may not exist yet. Throws InputError
/// naming `path` for a cycle of links.
std::string resolve_symlinks(const std::string& path);

/// `path` + ".bak": where save_with_backup keeps the previous version.
std::string backup_path(const std::string& path);

/// Saves `bytes` to `path` atomically and keeps the previous content of `path`, if there was a
/// file, as `PATH.bak` (itself replaced atomically, before the new content goes in, with the old
/// file's mode and owner). Whatever step fails, `path` keeps its old content and `PATH.bak` is
/// either its old self or the old `path`. For a symlink, `PATH` is the file it leads to: the
/// backup sits beside that file. A `.bak` that is itself a symlink or hard link is replaced, not
/// written through.
void save_with_backup(const std::string& path, const std::string& bytes, SaveIo& io = SaveIo::system());

template <class Text>
std::string text_to_save(const std::string& path, Text text) {
  try {
    return text();
  } catch (const InputError& e) {
    throw InputError(path + ": cannot be saved: " + e.what() + "; the file is unchanged");
  }
}

}  // namespace handrig
