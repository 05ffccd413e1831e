#include "mesh/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "dffd/error.h"

namespace handrig {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& step, int error, bool unchanged = true) {
  throw InputError(path + ": cannot be written: " + step + " failed (" + std::strerror(error) + ")" +
                   (unchanged ? "; the file is unchanged" : ""));
}

}  // namespace

int SaveIo::create(const std::string& path) { return ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666); }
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

void write_atomically(const std::string& path, const std::string& bytes, SaveIo& io) {
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");

  std::string temporary;
  int fd = -1;
  for (int attempt = 0; fd < 0; ++attempt) {
    std::string name(1, '.');
    name += target.filename().string();
    name += ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    temporary = (folder / name).string();
    fd = io.create(temporary);
    if (fd < 0 && (errno != EEXIST || attempt > 100)) fail(path, "creating a temporary file in its folder", errno);
  }
  const auto give_up = [&](const char* step) {
    const int error = errno;
    io.close(fd);
    ::unlink(temporary.c_str());
    fail(path, step, error);
  };
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = io.write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) give_up("writing");
    done += static_cast<std::size_t>(n);
  }
  if (io.fsync(fd) != 0) give_up("flushing to disk (fsync)");
  if (io.close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    fail(path, "closing", error);
  }
  if (io.rename(temporary, path) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    fail(path, "renaming the temporary file over it", error);
  }
  if (io.sync_folder(folder.string()) != 0)
    throw InputError(path + ": saved, but flushing its folder to disk failed (" + std::strerror(errno) +
                     "): a crash now could still lose the change");
}

std::string backup_path(const std::string& path) { return path + ".bak"; }

void save_with_backup(const std::string& path, const std::string& bytes, SaveIo& io) {
  std::error_code error;
  if (fs::is_regular_file(path, error)) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream old;
    old << in.rdbuf();
    if (!in.good() && !in.eof()) throw InputError(path + ": cannot be saved: reading the previous version for " +
                                                  backup_path(path) + " failed; the file is unchanged");
    try {
      write_atomically(backup_path(path), old.str(), io);
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + "; " + path + " is unchanged");
    }
  }
  write_atomically(path, bytes, io);
}

}  // namespace handrig
