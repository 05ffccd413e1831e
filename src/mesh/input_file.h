#pragma once
// Reading a whole input file (mesh, rig, pose, skeleton, job, script) safely: only regular files
// (a FIFO would block forever, /dev/zero never ends, a folder is not a file), never more than a
// cap, and never blocking on open. Every reader of handrig goes through read_input_file.
#include <cstddef>
#include <string>
#include <string_view>

namespace handrig {

/// Largest JSON file handrig reads (rig, pose, skeleton, job, animation): 256 MiB. The bundled rig
/// is about 1 MB; a parsed JSON value takes several times its text in memory.
inline constexpr std::size_t kMaxJsonBytes = std::size_t{256} << 20;
/// Largest mesh file: 2 GiB (about 40 million binary STL triangles).
inline constexpr std::size_t kMaxMeshBytes = std::size_t{2} << 30;
/// Largest script file: 64 MiB.
inline constexpr std::size_t kMaxScriptBytes = std::size_t{64} << 20;

/// The bytes of the regular file at `path` (symlinks are followed). Throws InputError
/// `PATH: what` when it does not exist, is a folder, a FIFO, a device or a socket, is larger than
/// `max_bytes` (the message gives both sizes), or cannot be opened or read.
std::string read_input_file(const std::string& path, std::size_t max_bytes);
/// read_input_file's checks without reading: for the readers that hand the path to a library
/// (tinygltf, Assimp), which would otherwise open a FIFO or a device. Throws as read_input_file.
void check_input_file(const std::string& path, std::size_t max_bytes);

/// `text` with bytes that are not printable ASCII (controls, DEL, bytes >= 0x80) shown as \xNN, so
/// that a message quoting a file's content prints safely on any terminal.
std::string printable(std::string_view text);

}  // namespace handrig
