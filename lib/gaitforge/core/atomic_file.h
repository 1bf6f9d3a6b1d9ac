#pragma once
// Results are written whole or not at all: the text goes to a temporary file in the same
// folder, which is flushed and then renamed over the target. A run killed half-way leaves the
// previous file (or none), never half of one.
//
// The temporary for DIR/NAME is DIR/.gaitforge-tmp.<pid>.NAME: a prefix no user file has by
// accident and the writing process's id, so that a later run can tell a leftover of ours (its
// process gone) from anything else (run/results_folder.h). It is created with
// O_CREAT | O_EXCL | O_NOFOLLOW, and the rename replaces a symbolic link at NAME instead of
// following it. The folders on the way are opened as core/results_root.h says: below a live
// ResultsRoot no link is followed.
#include <optional>
#include <string>
#include <string_view>

#include <sys/types.h>

#include "gaitforge/core/file_descriptor.h"

namespace gaitforge {

// A file written whole or not at all whose text arrives piece by piece (an export too large to
// hold in memory): the pieces go, buffered, to the temporary, which commit() syncs and renames
// over the target. A writer destroyed before commit() (an error, Ctrl-C) removes its
// temporary, so the target is the previous file or none, never part of one.
class AtomicFileWriter {
 public:
  // Opens the target's folder (created if absent, no link followed below a results root) and
  // creates the temporary; throws Error naming the path when it cannot.
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  // Appends `text`; throws Error when the disk refuses it.
  void write(std::string_view text);
  // Flushes, syncs and renames the temporary over the target; throws Error when it cannot.
  void commit();

 private:
  void flush();
  [[noreturn]] void fail(const std::string& what, int err);

  std::string path_, name_, temp_name_;
  FileDescriptor folder_, file_;
  std::string buffer_;
  bool committed_ = false;
};

// Throws gaitforge::Error when the file cannot be written, naming the path (and the link, when
// a symbolic link inside the results folder is in the way).
void writeFileAtomically(const std::string& path, const std::string& content);

// The name of this process's temporary for a file named `name`: ".gaitforge-tmp.<pid>.name".
// For anything else that must write a file whole (gnuplot's image): create
// DIR/temporaryNameFor(NAME) with openFileForWriting (core/results_root.h, O_CREAT | O_EXCL),
// fill it, then renameForWriting it to DIR/NAME.
std::string temporaryNameFor(const std::string& name);

// The process id in a temporary's name of that form, nullopt for any other name.
std::optional<pid_t> temporaryOwner(const std::string& name);

}  // namespace gaitforge
