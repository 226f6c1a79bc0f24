#pragma once
// Files appear whole or not at all: a reader, or a run that was killed, never leaves or sees half a file.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace gd::io {

// `write` fills a temporary file beside `target` (".<name>.tmp.<pid>.<n>.<machine>") and must have closed it on return;
// it is then synced to disk and renamed over `target`, and the directory is synced so the rename persists.
// If `write` throws, the temporary file is removed, `target` is untouched and the exception propagates.
// A process killed mid-write leaves only its temporary file behind.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(const std::filesystem::path& tmp)>& write);

void write_text_atomically(const std::filesystem::path& target, std::string_view text);

// "" if write_atomically could make its temporary beside `target` (one is made and removed), else why not:
// checked before a long run, since access(2) says yes to root on a read-only file system.
std::string cannot_write_beside(const std::filesystem::path& target);

// Whether `name` (a file name in target's directory) is one of write_atomically's temporaries for `target`.
bool is_temporary_of(const std::filesystem::path& target, std::string_view name);

// Removes the temporaries of `target` that killed writers left: those made on this machine whose writer (the pid
// in the name) is no longer running (another machine's are left to it). Returns how many. (A sweep, which
// locks each target, removes them all.)
std::size_t remove_temporaries_of_dead_writers(const std::filesystem::path& target);

}  // namespace gd::io
