#pragma once
// A body file (doc/bodies.md) as URDF, for `gaitforge export-urdf`: the body read as the
// quadruped's phases read it, built as they build it (design genes at their ranges' middles,
// the body the file describes), and written by model/urdf_export.h.
#include <string>

namespace gaitforge {

// Throws InputError for a body file with a mistake (its file and line), as a study naming it
// would be refused.
std::string bodyFileAsUrdf(const std::string& body_path);

}  // namespace gaitforge
