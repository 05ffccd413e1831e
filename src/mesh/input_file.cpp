#include "mesh/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "dffd/error.h"

namespace handrig {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw InputError(path + ": " + what); }

std::string size_text(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20)) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "is a folder, not a file";
  if (S_ISFIFO(mode)) return "is a FIFO (named pipe), not a regular file: handrig reads only regular files";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a regular file: handrig reads only regular files";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file: handrig reads only regular files";
  return "is not a regular file: handrig reads only regular files";
}

}  // namespace

void check_input_file(const std::string& path, std::size_t max_bytes) {
  if (path.empty()) throw InputError("an empty file name was given");
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    if (errno == ENOENT) fail(path, "no such file");
    fail(path, std::string("cannot be accessed: ") + std::strerror(errno));
  }
  if (!S_ISREG(info.st_mode)) fail(path, kind_of(info.st_mode));
  const auto size = static_cast<std::size_t>(info.st_size);
  if (size > max_bytes)
    fail(path, "is " + size_text(size) + ", more than the " + size_text(max_bytes) + " handrig reads from such a file");
}

std::string read_input_file(const std::string& path, std::size_t max_bytes) {
  check_input_file(path, max_bytes);
  struct stat info {};
  // O_NONBLOCK: should the path be swapped for a FIFO after the check, open does not wait for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) fail(path, std::string("cannot be opened: ") + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  if (::fstat(fd, &info) != 0) fail(path, std::string("cannot be read: ") + std::strerror(errno));
  if (!S_ISREG(info.st_mode)) fail(path, kind_of(info.st_mode));
  const auto size = static_cast<std::size_t>(info.st_size);
  if (size > max_bytes)
    fail(path, "is " + size_text(size) + ", more than the " + size_text(max_bytes) + " handrig reads from such a file");
  std::string bytes(size, '\0');
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::read(fd, bytes.data() + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(path, std::string("cannot be read: ") + std::strerror(errno));
    if (n == 0) break;  // shrank while being read: take what is there
    done += static_cast<std::size_t>(n);
  }
  bytes.resize(done);
  return bytes;
}

std::string printable(std::string_view text) {
  static const char* const kHex = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 15];
    }
  }
  return out;
}

}  // namespace handrig
