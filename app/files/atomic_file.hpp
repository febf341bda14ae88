// Files that are either whole or absent: written to a temporary file in the same
// directory, then renamed over the target (rename is atomic within one file system).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gimbal {

struct FileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Replaces the file at `path` with `bytes`, keeping its permissions; a symbolic link is
// followed (the file it points to is replaced). Anything at `path` but a regular file or a
// link to one (a device, a FIFO, a directory) is refused. On failure it throws FileError
// naming the path and the reason, and leaves neither a partial file nor its temporary behind.
void writeFileAtomically(const std::string& path, std::string_view bytes);

// Throws the FileError writeFileAtomically would for what is at `path` now (a link that
// cannot be followed, or not a regular file), so that a command refuses before its work.
void checkWritableTarget(const std::string& path);

// The whole of a regular file of at most `maxBytes` bytes. FileError naming the path and
// the reason if it cannot be read, is not a regular file (a device such as /dev/zero, a
// FIFO, a directory) or is larger. A FIFO is refused without waiting for a writer.
std::string readFile(const std::string& path, std::size_t maxBytes);

}  // namespace gimbal
