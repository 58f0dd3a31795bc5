// The advisory lock of a directory's writes (io/directory_lock.h) and AtomicFileSet's commit
// under it: a second writer waits while the first holds the lock (and, without the lock,
// does not), two processes committing sets of the same names end with one writer's set, a
// termination signal ends the wait with nothing replaced (an ignored one does not), a missing
// directory is refused by name, an unreadable one written unlocked, and nothing but the set's
// files is left in the directory.
#include "src/io/directory_lock.h"

#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "src/io/atomic_file.h"
#include "tests/io/io_test_util.h"

namespace ninatune::io {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::ScratchDir;
using testing::ThrowsInputError;

const std::vector<std::string> kNames = {"a.md", "b.md", "c.md", "d.json"};

// Entries of `dir` that are temporaries of a set (`.<name>.tmp.XXXXXX`).
int TemporariesIn(const fs::path& dir) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename().string().find(".tmp.") != std::string::npos) ++n;
  }
  return n;
}

TEST(DirectoryLockTest, ASecondNonBlockingAcquireFailsWhileTheFirstIsHeld) {
  ScratchDir dir;
  fs::create_directory_symlink(dir.path(), dir.path().string() + "_link");
  {
    const DirectoryLock first(dir.path().string(), LockWait::kUntilHeld);
    ASSERT_EQ(first.state(), DirectoryLock::State::kHeld);
    // A second open() of the directory is another open file description, as another process
    // would have: flock locks of two descriptions exclude each other within one process too.
    const DirectoryLock second(dir.path().string(), LockWait::kNoWait);
    EXPECT_EQ(second.state(), DirectoryLock::State::kBusy);
    // "d", "d/." and a symbolic link to d are one directory: the lock is of its inode.
    const DirectoryLock third((dir.path() / ".").string(), LockWait::kNoWait);
    EXPECT_EQ(third.state(), DirectoryLock::State::kBusy);
    const DirectoryLock linked(dir.path().string() + "_link", LockWait::kNoWait);
    EXPECT_EQ(linked.state(), DirectoryLock::State::kBusy);
    // Another process (forked now, it shares `first`'s description, so it opens its own).
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      const DirectoryLock other(dir.path().string(), LockWait::kNoWait);
      ::_exit(other.state() == DirectoryLock::State::kBusy ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the child got the lock";
    // Nothing was created in the directory to lock it.
    EXPECT_TRUE(fs::is_empty(dir.path()));
  }
  const DirectoryLock after(dir.path().string(), LockWait::kNoWait);
  EXPECT_EQ(after.state(), DirectoryLock::State::kHeld);
  EXPECT_TRUE(fs::is_empty(dir.path()));
  fs::remove(dir.path().string() + "_link");
}

// A child process forked before the parent takes the lock (a forked child would share the
// parent's lock descriptor, and so its lock): it waits for `go`, stages a set of `kNames` with
// `contents` into `dir`, reports on `ready`, then commits under `lock`.
struct Child {
  pid_t pid = -1;
  int go = -1;     // the parent writes here
  int ready = -1;  // the parent reads here
};

template <typename Body>
Child ForkChild(Body body) {
  int go[2], ready[2];
  if (::pipe(go) != 0 || ::pipe(ready) != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(go[1]);
    ::close(ready[0]);
    char c = 0;
    if (::read(go[0], &c, 1) != 1) ::_exit(3);
    body(ready[1]);
    ::_exit(0);
  }
  ::close(go[0]);
  ::close(ready[1]);
  return {pid, go[1], ready[0]};
}

// Lets the child go and waits until it has staged its set.
void StartAndWaitStaged(const Child& child) {
  ASSERT_EQ(::write(child.go, "g", 1), 1);
  char c = 0;
  ASSERT_EQ(::read(child.ready, &c, 1), 1);
  ::close(child.go);
  ::close(child.ready);
}

void StageAndCommit(const fs::path& dir, const std::string& contents, CommitLock lock, int ready) {
  try {
    AtomicFileSet set(lock);
    for (const std::string& name : kNames) set.Stage((dir / name).string(), contents + " " + name);
    if (::write(ready, "s", 1) != 1) ::_exit(3);
    set.Commit();
  } catch (...) {
    ::_exit(4);
  }
}

// While one process holds the directory's lock, another's commit of a set into it waits
// (nothing renamed, its temporaries staged); when the lock goes, the set is committed whole.
// The same child committing with CommitLock::kNone (no lock taken) renames at once
// while the lock is held: the lock, not timing, keeps the writers apart.
TEST(DirectoryLockTest, ACommitWaitsWhileAnotherHoldsTheDirectorysLockAndOnlyThen) {
  for (const CommitLock mode : {CommitLock::kEachDirectory, CommitLock::kNone}) {
    ScratchDir dir;
    for (const std::string& name : kNames) dir.Write(name, "old " + name);
    const Child child =
        ForkChild([&](int ready) { StageAndCommit(dir.path(), "new", mode, ready); });
    ASSERT_GT(child.pid, 0);
    auto held = std::make_unique<DirectoryLock>(dir.path().string(), LockWait::kUntilHeld);
    ASSERT_EQ(held->state(), DirectoryLock::State::kHeld);
    StartAndWaitStaged(child);  // the commit starts now
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    for (const std::string& name : kNames) {
      EXPECT_EQ(ReadText(dir.File(name)),
                (mode == CommitLock::kEachDirectory ? "old " : "new ") + name)
          << "while the lock is held";
    }
    if (mode == CommitLock::kEachDirectory) {
      EXPECT_EQ(TemporariesIn(dir.path()), 4);
    }
    held.reset();
    int status = 0;
    ASSERT_EQ(::waitpid(child.pid, &status, 0), child.pid);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
    for (const std::string& name : kNames) EXPECT_EQ(ReadText(dir.File(name)), "new " + name);
    EXPECT_EQ(TemporariesIn(dir.path()), 0);
  }
}

// Two processes committing sets of the same names, each its own contents, many times over,
// end with one complete set: every file from the same writer and round. (Without the lock
// the renames of two commits can interleave, but whether they do in a given run depends on
// the scheduler, so the test above shows the exclusion deterministically.)
TEST(DirectoryLockTest, TwoProcessesCommittingOneDirectoryEndWithOneWritersCompleteSet) {
  ScratchDir dir;
  constexpr int kRounds = 60;
  std::vector<pid_t> writers;
  for (const std::string writer : {"first", "second"}) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      try {
        for (int round = 0; round < kRounds; ++round) {
          AtomicFileSet set;
          for (const std::string& name : kNames) {
            set.Stage(dir.File(name), writer + " round " + std::to_string(round));
          }
          set.Commit();
        }
      } catch (...) {
        ::_exit(4);
      }
      ::_exit(0);
    }
    writers.push_back(child);
  }
  for (const pid_t writer : writers) {
    int status = 0;
    ASSERT_EQ(::waitpid(writer, &status, 0), writer);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  }
  const std::string last = ReadText(dir.File(kNames.front()));
  EXPECT_TRUE(last == "first round 59" || last == "second round 59") << last;
  for (const std::string& name : kNames) EXPECT_EQ(ReadText(dir.File(name)), last) << name;
  EXPECT_EQ(TemporariesIn(dir.path()), 0);
}

// A child that, with `action` set for `sig` and termination signals deferred (as every
// command has them), stages "new" over every file of kNames in `dir` and commits. Exit 0
// when committed with no signal pending, 6 committed with one pending, 5 when the commit
// threw (with the guard gone by then, a signal whose action is the default has ended the
// process first).
Child ForkDeferringCommitter(const ScratchDir& dir, int sig, void (*action)(int)) {
  return ForkChild([&dir, sig, action](int ready) {
    ::signal(sig, action);
    try {
      const DeferredTerminationSignals deferred;
      AtomicFileSet set;
      for (const std::string& name : kNames) set.Stage(dir.File(name), "new " + name);
      if (::write(ready, "s", 1) != 1) ::_exit(3);
      set.Commit();
      ::_exit(deferred.pending() ? 6 : 0);
    } catch (const std::runtime_error&) {
      ::_exit(5);
    }
  });
}

// A SIGTERM while a commit waits for the lock (the writer holds DeferredTerminationSignals,
// as every command does) ends the wait: nothing replaced, no temporary left, and the process
// then ends with the signal.
TEST(DirectoryLockTest, ATerminationSignalEndsTheWaitWithNothingReplaced) {
  ScratchDir dir;
  for (const std::string& name : kNames) dir.Write(name, "old " + name);
  const Child child = ForkDeferringCommitter(dir, SIGTERM, SIG_DFL);
  ASSERT_GT(child.pid, 0);
  const DirectoryLock held(dir.path().string(), LockWait::kUntilHeld);
  StartAndWaitStaged(child);
  std::this_thread::sleep_for(std::chrono::milliseconds(150));  // waiting for the lock now
  ASSERT_EQ(::kill(child.pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child.pid, &status, 0), child.pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exit " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  for (const std::string& name : kNames) EXPECT_EQ(ReadText(dir.File(name)), "old " + name);
  EXPECT_EQ(TemporariesIn(dir.path()), 0);
}

// An ignored signal stays ignored while signals are deferred (`nohup ninatune ...`, a
// background job whose SIGINT is ignored): a SIGHUP while the commit waits for the lock does
// not end the wait, and the set is committed when the lock goes.
TEST(DirectoryLockTest, AnIgnoredSignalDoesNotEndTheWait) {
  ScratchDir dir;
  for (const std::string& name : kNames) dir.Write(name, "old " + name);
  const Child child = ForkDeferringCommitter(dir, SIGHUP, SIG_IGN);
  ASSERT_GT(child.pid, 0);
  auto held = std::make_unique<DirectoryLock>(dir.path().string(), LockWait::kUntilHeld);
  StartAndWaitStaged(child);
  std::this_thread::sleep_for(std::chrono::milliseconds(150));  // waiting for the lock now
  ASSERT_EQ(::kill(child.pid, SIGHUP), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // several polls
  held.reset();
  int status = 0;
  ASSERT_EQ(::waitpid(child.pid, &status, 0), child.pid);
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 0);  // 5: the wait ended by the ignored signal
  for (const std::string& name : kNames) EXPECT_EQ(ReadText(dir.File(name)), "new " + name);
  EXPECT_EQ(TemporariesIn(dir.path()), 0);
}

// A directory that does not exist or is a file is core::InputError naming it (exit 2). One
// its writer may write into but not read (mode 0333: the commit's open() fails with EACCES)
// is written unlocked, with a warning: the set is committed whole. One below a directory its
// writer cannot search (mode 0700, another's: open() fails with EACCES too) is not
// "unreadable": it is core::InputError naming the directory that cannot be searched. The
// tests run as root, whom permissions do not stop, so those parts run in a child that has
// become "nobody".
TEST(DirectoryLockTest, AMissingDirectoryIsRefusedByNameAndAnUnreadableOneWrittenUnlocked) {
  ScratchDir dir;
  const std::string file = dir.Write("file", "x");
  EXPECT_TRUE(ThrowsInputError([&] { DirectoryLock lock(dir.File("missing"), LockWait::kNoWait); },
                               dir.File("missing"), 0, "", "No such file or directory"));
  EXPECT_TRUE(ThrowsInputError([&] { DirectoryLock lock(file, LockWait::kNoWait); }, file, 0, "",
                               "Not a directory"));

  const fs::path unreadable = dir.path() / "unreadable";
  fs::create_directory(unreadable);
  std::ofstream(unreadable / "a.md") << "old a";
  ASSERT_EQ(::chmod(dir.path().c_str(), 0755), 0);
  ASSERT_EQ(::chmod(unreadable.c_str(), 0333), 0);
  const fs::path closed = dir.path() / "closed";
  fs::create_directories(closed / "inner");
  ASSERT_EQ(::chmod(closed.c_str(), 0700), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(3);
    if (::access(dir.path().c_str(), X_OK) != 0) ::_exit(3);  // a parent not searchable
    try {
      const DirectoryLock lock(unreadable.string(), LockWait::kNoWait);
      if (lock.state() != DirectoryLock::State::kUnsupported) ::_exit(4);
    } catch (...) {
      ::_exit(5);
    }
    if (!ThrowsInputError(
            [&] { DirectoryLock lock((closed / "inner").string(), LockWait::kNoWait); },
            (closed / "inner").string(), 0, "",
            "the directory '" + closed.string() + "' on its path cannot be searched")) {
      ::_exit(7);
    }
    try {
      AtomicFileSet set;
      set.Stage((unreadable / "a.md").string(), "new a");
      set.Stage((unreadable / "b.md").string(), "new b");
      set.Commit();
    } catch (...) {
      ::_exit(6);
    }
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << status;
  if (WEXITSTATUS(status) == 3) GTEST_SKIP() << "cannot run as the user nobody here";
  EXPECT_NE(WEXITSTATUS(status), 7) << "a directory below an unsearchable one taken as unreadable";
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the unreadable directory was not written unlocked";
  ASSERT_EQ(::chmod(unreadable.c_str(), 0755), 0);
  EXPECT_EQ(ReadText((unreadable / "a.md").string()), "new a");
  EXPECT_EQ(ReadText((unreadable / "b.md").string()), "new b");
  EXPECT_EQ(TemporariesIn(unreadable), 0);
}

// A committed set leaves exactly its files in the directories it wrote, nothing else (no
// lock file, no temporary). A set of one file takes no lock (its one rename is atomic): it is
// written at once while another holds the directory's lock.
TEST(DirectoryLockTest, ACommittedSetLeavesExactlyItsFilesInTheDirectory) {
  ScratchDir dir;
  fs::create_directory(dir.path() / "sub");
  AtomicFileSet set;
  set.Stage(dir.File("a.md"), "a");
  set.Stage((dir.path() / "sub" / "b.md").string(), "b");
  set.Stage((dir.path() / "." / "c.md").string(), "c");  // the same directory, locked once
  set.Commit();
  EXPECT_EQ(dir.Entries(), (std::vector<std::string>{"a.md", "c.md", "sub"}));
  std::vector<std::string> sub;
  for (const auto& entry : fs::directory_iterator(dir.path() / "sub")) {
    sub.push_back(entry.path().filename().string());
  }
  EXPECT_EQ(sub, std::vector<std::string>{"b.md"});
  EXPECT_EQ(ReadText(dir.File("c.md")), "c");

  const Child child = ForkChild([&](int ready) {
    try {
      WriteFileAtomically(dir.File("one.md"), "x");
    } catch (...) {
      ::_exit(4);
    }
    if (::write(ready, "s", 1) != 1) ::_exit(3);
  });
  ASSERT_GT(child.pid, 0);
  const DirectoryLock held(dir.path().string(), LockWait::kUntilHeld);
  StartAndWaitStaged(child);  // returns once the file was written, while the lock is held
  EXPECT_EQ(ReadText(dir.File("one.md")), "x");
  int status = 0;
  ASSERT_EQ(::waitpid(child.pid, &status, 0), child.pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_EQ(dir.Entries(), (std::vector<std::string>{"a.md", "c.md", "one.md", "sub"}));
}

// Two commands into one root: one that failed removes the empty directory it created
// (CreatedDirectories::RemoveEmpty) while another, holding the root's lock, is about to
// stage its first file there (CreateAndStage holds the lock from creating the directory
// until its files are staged). The removal waits for the lock, then finds the directory
// holding the other's temporary and leaves it: the other's commit writes into it. Without
// the lock, the child would remove the directory at once, under the writer.
TEST(DirectoryLockTest, AnEmptyCreatedDirectoryIsRemovedOnlyUnderTheRootsLock) {
  ScratchDir root;
  const fs::path created = root.path() / "nina" / "stiffness_scale_0.8";
  int removal[2];
  ASSERT_EQ(::pipe(removal), 0);
  const Child child = ForkChild([&](int ready) {
    try {
      CreatedDirectories directories(root.path().string());
      {
        AtomicFileSet set;  // abandoned: its temporaries go, the directories stay empty
        directories.CreateAndStage(created.string(), {{"trace.csv", "first"}}, &set);
      }
      if (::write(ready, "c", 1) != 1) ::_exit(3);
      char c = 0;
      if (::read(removal[0], &c, 1) != 1) ::_exit(3);
      directories.RemoveEmpty();
    } catch (...) {
      ::_exit(4);
    }
  });
  ASSERT_GT(child.pid, 0);
  ASSERT_EQ(::write(child.go, "g", 1), 1);
  char c = 0;
  ASSERT_EQ(::read(child.ready, &c, 1), 1);  // created, staged, abandoned: empty now
  ASSERT_TRUE(fs::is_empty(created));
  // The other writer: the root's lock, then its file staged in the directory it found.
  auto held = std::make_unique<DirectoryLock>(root.path().string(), LockWait::kUntilHeld);
  ASSERT_EQ(::write(removal[1], "r", 1), 1);  // the removal starts now
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_TRUE(fs::is_directory(created)) << "removed under the writer holding the lock";
  AtomicFileSet set;
  set.Stage((created / "trace.csv").string(), "second");
  int status = 0;
  EXPECT_EQ(::waitpid(child.pid, &status, WNOHANG), 0) << "the removal did not wait";
  held.reset();  // the removal goes now and meets the staged temporary
  ASSERT_EQ(::waitpid(child.pid, &status, 0), child.pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  ASSERT_TRUE(fs::is_directory(created));
  set.Commit();
  EXPECT_EQ(ReadText((created / "trace.csv").string()), "second");
  ::close(removal[0]);
  ::close(removal[1]);
}

// CreateAndStage takes the root's lock itself: while another holds it, a child's
// CreateAndStage waits, creating nothing, and goes on (creates, stages) once it is released.
TEST(DirectoryLockTest, CreateAndStageWaitsForTheRootsLock) {
  ScratchDir root;
  const fs::path created = root.path() / "nina" / "stiffness_scale_0.8";
  const Child child = ForkChild([&](int ready) {
    try {
      CreatedDirectories directories(root.path().string());
      AtomicFileSet set;
      directories.CreateAndStage(created.string(), {{"trace.csv", "staged"}}, &set);
      if (::write(ready, "s", 1) != 1) ::_exit(3);
      set.Commit();
    } catch (...) {
      ::_exit(4);
    }
  });
  ASSERT_GT(child.pid, 0);
  auto held = std::make_unique<DirectoryLock>(root.path().string(), LockWait::kUntilHeld);
  ASSERT_EQ(held->state(), DirectoryLock::State::kHeld);
  ASSERT_EQ(::write(child.go, "g", 1), 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  pollfd staged{child.ready, POLLIN, 0};
  EXPECT_EQ(::poll(&staged, 1, 0), 0) << "staged while another held the root's lock";
  EXPECT_FALSE(fs::exists(root.path() / "nina")) << "created while another held the lock";
  held.reset();
  char c = 0;
  ASSERT_EQ(::read(child.ready, &c, 1), 1);
  int status = 0;
  ASSERT_EQ(::waitpid(child.pid, &status, 0), child.pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_EQ(ReadText((created / "trace.csv").string()), "staged");
  ::close(child.go);
  ::close(child.ready);
}

// create_directories that fails after creating some levels (a name too long for the file
// system below two new ones): the levels it made are recorded and removed by RemoveEmpty.
TEST(DirectoryLockTest, LevelsOfAFailedCreationAreRemoved) {
  ScratchDir root;
  CreatedDirectories directories(root.path().string());
  AtomicFileSet set;
  const fs::path too_long = root.path() / "a" / "b" / std::string(300, 'x');
  EXPECT_THROW(directories.CreateAndStage(too_long.string(), {}, &set), std::exception);
  ASSERT_TRUE(fs::is_directory(root.path() / "a" / "b")) << "nothing was created before";
  directories.RemoveEmpty();
  EXPECT_TRUE(fs::is_empty(root.path()));
}

// RemoveEmptyDirectories removes the empty directories only: one holding a file stays, and
// a file that took a listed directory's name is never removed.
TEST(DirectoryLockTest, RemoveEmptyDirectoriesNeverRemovesAFileOrANonEmptyDirectory) {
  ScratchDir root;
  fs::create_directories(root.path() / "a" / "empty");
  fs::create_directories(root.path() / "a" / "full");
  std::ofstream(root.path() / "a" / "full" / "kept.md") << "kept";
  std::ofstream(root.path() / "a" / "file") << "a file where a directory was";
  RemoveEmptyDirectories({(root.path() / "a" / "empty").string(),
                          (root.path() / "a" / "full").string(),
                          (root.path() / "a" / "file").string(), (root.path() / "a").string()});
  EXPECT_FALSE(fs::exists(root.path() / "a" / "empty"));
  EXPECT_EQ(ReadText((root.path() / "a" / "full" / "kept.md").string()), "kept");
  EXPECT_EQ(ReadText((root.path() / "a" / "file").string()), "a file where a directory was");
}

}  // namespace
}  // namespace ninatune::io
