// Reading a whole file the suite did not write (goldens, lists), safely: a FIFO must not hang the
// run, /dev/zero must not fill the memory, a directory is not an empty file.
#pragma once
#include <cstddef>
#include <string>

namespace ff {

// The kind of file system object at `path` in words ("FIFO", "character device", "directory",
// "socket", "block device", "regular file"), following symbolic links; "" when stat fails.
std::string file_kind(const std::string& path);

// The whole content of the regular file at `path` (symbolic links followed). Throws
// std::runtime_error "<path>: <why>" when it cannot be opened, is not a regular file (the kind is
// named), or holds more than maxBytes bytes (both sizes named). Opens without blocking, so a FIFO
// is refused rather than waited on.
std::string read_regular_file(const std::string& path, std::size_t maxBytes);

}  // namespace ff
