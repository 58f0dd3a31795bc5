// Atomic file replacement (DESIGN.md section 8): every file ninatune writes (plant, gains,
// traces, metrics, exports) goes through WriteFileAtomically, so a reader sees either the old
// file or the complete new one, never a partial write, and a failed write leaves no trace.
//
// How: the contents go to a temporary file `.<name>.tmp.XXXXXX` created in the target's own
// directory (so the rename stays on one file system), which is flushed with fsync, given the
// target's permissions (an existing target's mode is kept; a new file gets 0644), renamed over
// the target (atomic on POSIX), and the directory is fsync'ed so the rename survives a crash.
// On any failure the temporary file is removed and the old target is untouched. A temporary
// of the same target older than an hour (its writer was killed) is removed by the next write. A symbolic
// link at the target is replaced by a regular file (rename does not follow links). A target
// that is a device, FIFO or socket (also through a link) is refused, since the rename would
// replace it: `--out /dev/null` as root must not remove /dev/null.
//
// Thread safety: safe to call concurrently for different paths; concurrent writers of the same
// path each succeed atomically and the last rename wins.
#pragma once

#include <string>
#include <string_view>

namespace ninatune::io {

// Replaces (or creates) `path` with `contents`. Throws core::InputError when the target's
// directory does not exist, is not a directory or is not writable, or when `path` names a
// directory or another non-regular file; std::runtime_error (naming the path and the system error) for any other I/O
// failure (disk full, ...).
void WriteFileAtomically(const std::string& path, std::string_view contents);

}  // namespace ninatune::io
