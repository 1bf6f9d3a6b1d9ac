#pragma once
// Writes that stay inside the results folder they are meant for. Results folders travel (a
// colleague's, a cluster job's, a paper's supplement), so a symbolic link inside one, at a file
// (best.json -> ~/.bashrc) or at a folder (phase/ga/seed-1 -> /elsewhere), must not carry a
// write out of it.
//
// The folder a command writes into (run's, compare's and evaluate's --out; the folder given to
// plot, export and animate) is opened once as a ResultsRoot. It may itself be a link, or lie
// below links: the user named it. While the ResultsRoot lives, every write to a path below it
// (core/atomic_file.h and the functions here) starts from its descriptor and walks down one
// name at a time with openat(O_DIRECTORY | O_NOFOLLOW), creating absent folders with mkdirat;
// a name that is a symbolic link is refused with an Error naming it, and the file itself is
// opened with O_NOFOLLOW (or replaced by rename, which replaces a link instead of following it).
//
// Paths are matched to a root by their text, lexically normalized ("out/./a" is below "out");
// a relative path and an absolute root are compared through the working folder the root was
// opened in, so a later change of the working folder (simbody-cmaes enters a scratch folder)
// moves no write. A path below no live root (library code used on its own, tests) is opened as
// named, links followed, as a plain program would.
#include <string>
#include <vector>

#include <sys/types.h>

#include "gaitforge/core/file_descriptor.h"

namespace gaitforge {

class ResultsRoot {
 public:
  // Opens the folder `path`, first creating it with its parents when `create` (links on the way
  // are followed: the user named the path), and registers it as a root of writes for the
  // lifetime of this object. Throws InputError naming the path when it is "", cannot be created
  // or is not a folder.
  explicit ResultsRoot(const std::string& path, bool create = true);
  ~ResultsRoot();
  ResultsRoot(const ResultsRoot&) = delete;
  ResultsRoot& operator=(const ResultsRoot&) = delete;

  const std::string& path() const { return path_; }
  // The opened folder: stays valid while this object lives, wherever its path later points.
  int descriptor() const { return fd_.get(); }

 private:
  friend class RootRegistry;
  std::string path_;
  std::string normal_;  // path_ as matched: absolute when path_ was, lexically normal
  std::string cwd_;     // the working folder at opening, for relative paths against absolute roots
  FileDescriptor fd_;
};

// The folder `path`, opened (O_DIRECTORY) for writing into: below a live ResultsRoot, reached
// from it name by name without following a link, absent folders created; below none, created
// and opened as named. Throws Error naming the offending path when a name on the way is a
// symbolic link or not a folder, or the folder cannot be created; `writing`, when given, is
// the file the caller writes there, which the message names as what could not be written.
FileDescriptor openFolderForWriting(const std::string& path, const std::string& writing = "");

// openat(the folder of `path`, its name, flags | O_NOFOLLOW | O_CLOEXEC, mode), the folder
// opened by openFolderForWriting: a symbolic link at `path` or on its way is refused (Error
// naming it), never followed. E.g. a journal: openFileForWriting(path, O_WRONLY | O_APPEND);
// a temporary someone else writes into: O_WRONLY | O_CREAT | O_EXCL.
FileDescriptor openFileForWriting(const std::string& path, int flags, mode_t mode = 0644);

// Removes what `path` names, a file, a link (itself: what it points at stays) or a folder with
// everything in it (links inside removed, never followed), if anything; true when something was
// removed. The folders on the way are reached as by openFolderForWriting, but none is created:
// an absent one means there is nothing to remove.
bool removeForWriting(const std::string& path);

// Renames the file or folder `from` to `to` (renameat between folders opened as by
// openFolderForWriting, absent ones created), replacing a file or link that `to` names without
// following it.
void renameForWriting(const std::string& from, const std::string& to);

// The names in the opened folder `folder` but "." and "..", in no particular order. Throws
// Error when it cannot be read.
std::vector<std::string> entriesOf(int folder);

}  // namespace gaitforge
