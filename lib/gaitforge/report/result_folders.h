#pragma once
// Which folders of a results tree are results: every folder below the root except those whose
// name starts with a dot and everything beneath them (a comparison's .stale/, where runs the
// study no longer has are kept). export, plot and compare all look through a tree this way.
#include <filesystem>
#include <vector>

namespace gaitforge {

// The folders below `root` (root itself not included), parents before their children.
std::vector<std::filesystem::path> resultFolders(const std::filesystem::path& root);

}  // namespace gaitforge
