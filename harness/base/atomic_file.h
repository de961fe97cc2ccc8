// Atomic file replacement: a reader sees the old file or the new one, never half of either.
// The bytes go to a temporary file in the target's own folder (same file system, so rename(2) is
// atomic), are fsync'ed, and the temporary is renamed over the target. On any error the temporary
// is removed and std::runtime_error names the path and the system's reason.
#pragma once
#include <functional>
#include <string>

namespace ff {

// Writes `bytes` to `path` atomically.
void write_file_atomic(const std::string& path, const std::string& bytes);

// For writers that insist on opening the file themselves (OpenImageIO): `writer` receives the
// temporary's path, which ends in `suffix` (".png", so format-by-extension still works); the
// temporary is then fsync'ed and renamed over `path`. If `writer` throws, nothing is left behind.
void replace_file_atomic(const std::string& path, const std::string& suffix,
                         const std::function<void(const std::string& tmpPath)>& writer);

}  // namespace ff
