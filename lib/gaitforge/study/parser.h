#pragma once
// Reading a study file (TOML) into a StudySpec, checked against a Catalog. Every mistake a user
// can make is refused here, before anything runs, with one gaitforge::InputError that points at
// the offending key (file, line, column) and lists the valid choices when there is a set of
// them. doc/study-files.md is the reference of the format.
#include <string>

#include "gaitforge/study/catalog.h"
#include "gaitforge/study/study.h"

namespace gaitforge::study {

// Reads and parses the file at path. StudySpec::path is path; messages name the file by path.
// A file that cannot be read throws InputError(path, 0, 0, "cannot read study file: ...").
// A relative start_file is resolved from the folder of path.
StudySpec parseStudyFile(const std::string& path, const Catalog& catalog);

// Parses a study given as text. file_name appears in messages and in SourceLocation::file
// (pass a non-empty name: InputError::what() shows line and column only after a file name).
// StudySpec::path is "" and StudySpec::source is text. A relative start_file is kept relative
// (and checked from the working directory): text has no folder of its own.
StudySpec parseStudyText(const std::string& text, const std::string& file_name,
                         const Catalog& catalog);

}  // namespace gaitforge::study
