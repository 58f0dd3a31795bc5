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
// Several files replaced together (AtomicFileSet): every file is first written to its
// temporary beside its target and fsynced (Stage); only when all of them were written are
// they renamed over their targets, in the order staged (Commit). A failure before the commit
// (an unwritable directory, a full disk) removes every temporary and leaves every target as
// it was, byte for byte. What can still go wrong is a rename failing during the commit
// (EIO, a directory replaced or made read-only meanwhile): renames do not fail for lack of
// space or of permission in a directory where the temporary was just created, so this is
// rare, but it cannot be undone atomically. The targets renamed before it then hold their
// new contents, the failed one and the later ones keep their old contents, their
// temporaries are removed, and the error names both groups.
//
// Thread safety: safe to call concurrently for different paths; concurrent writers of the same
// path each succeed atomically and the last rename wins. One AtomicFileSet is used by one
// thread.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace ninatune::io {

// Replaces (or creates) `path` with `contents`. Throws core::InputError when the target's
// directory does not exist, is not a directory or is not writable, or when `path` names a
// directory or another non-regular file; std::runtime_error (naming the path and the system error) for any other I/O
// failure (disk full, ...).
void WriteFileAtomically(const std::string& path, std::string_view contents);

// Files replaced together or not at all (see above). Stage throws what WriteFileAtomically
// throws, before any target changed; the set's destructor removes every temporary not yet
// renamed, so a set abandoned by an exception leaves the targets as they were.
class AtomicFileSet {
 public:
  AtomicFileSet() = default;
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;
  ~AtomicFileSet();

  // Writes `contents` to a fsynced temporary beside `path`; `path` itself is not touched.
  // std::logic_error after Commit.
  void Stage(const std::string& path, std::string_view contents);
  // Renames every staged temporary over its target, in the order staged, then fsyncs their
  // directories. A failed rename throws std::runtime_error naming the targets already
  // replaced and those left as they were (whose temporaries are removed).
  void Commit();

 private:
  struct Staged {
    std::string path;
    std::string temporary;
    std::string directory;
  };
  std::vector<Staged> staged_;
  std::size_t renamed_ = 0;  // staged_[0, renamed_) are in place
  bool committed_ = false;
};

}  // namespace ninatune::io
