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

#include <sys/types.h>

namespace gaitforge {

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
