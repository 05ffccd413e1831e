#pragma once
// Replacing a file so that readers, and the disk after a crash, see either the old or the new
// content, never a partial one. Mesh files are saved with it; rig files are meant to be too.
#include <string>

namespace handrig {

/// Replaces the file at `path` with `bytes`, atomically: writes them to a new temporary file in
/// the same folder (so the rename cannot cross file systems), flushes it to disk (fsync), renames
/// it over `path`, then flushes the folder so the rename itself survives a crash.
///
/// Throws InputError, with a message naming `path`, when any step fails; `path` is then unchanged
/// and the temporary file is removed.
void write_atomically(const std::string& path, const std::string& bytes);

}  // namespace handrig
