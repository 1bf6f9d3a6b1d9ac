#include "gaitforge/core/results_root.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <optional>
#include <system_error>
#include <vector>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>

#include "gaitforge/core/error.h"

namespace gaitforge {

namespace fs = std::filesystem;

namespace {

// `path` as roots and paths are matched: lexically normal ("out/./a/../b" is "out/b"; the
// walk then goes to out/b, whatever a link at out/a would have made of "..").
fs::path matchable(const std::string& path) {
  return fs::path(path.empty() ? "." : path).lexically_normal();
}

}  // namespace

// The live roots, matched by every write. A command opens its root before its work starts and
// closes it after; the lock is for the threads of a comparison writing side by side.
class RootRegistry {
 public:
  struct Match {
    FileDescriptor root;  // a duplicate of the root's descriptor: the walk owns it
    std::string root_path;
    std::vector<std::string> names;  // from the root down to the path, each one folder or file
  };

  static void add(ResultsRoot* root) {
    const std::lock_guard<std::mutex> lock(mutex());
    roots().push_back(root);
  }
  static void remove(ResultsRoot* root) {
    const std::lock_guard<std::mutex> lock(mutex());
    auto& all = roots();
    for (auto it = all.begin(); it != all.end(); ++it)
      if (*it == root) {
        all.erase(it);
        return;
      }
  }

  // The innermost live root that `path` lies below (or is), and the names below it.
  static std::optional<Match> find(const std::string& path) {
    const fs::path wanted = matchable(path);
    const std::lock_guard<std::mutex> lock(mutex());
    const ResultsRoot* best = nullptr;
    std::vector<std::string> best_names;
    for (const ResultsRoot* root : roots()) {
      fs::path base(root->normal_), target = wanted;
      if (base.is_absolute() && !target.is_absolute())
        target = (fs::path(root->cwd_) / target).lexically_normal();
      else if (!base.is_absolute() && target.is_absolute())
        base = (fs::path(root->cwd_) / base).lexically_normal();
      const fs::path relative = target.lexically_relative(base);
      if (relative.empty() || *relative.begin() == "..") continue;  // not below this root
      std::vector<std::string> names;
      for (const fs::path& name : relative)
        if (!name.empty() && name != ".") names.push_back(name.string());
      if (best == nullptr || names.size() < best_names.size()) {
        best = root;
        best_names = std::move(names);
      }
    }
    if (best == nullptr) return std::nullopt;
    const int fd = ::fcntl(best->descriptor(), F_DUPFD_CLOEXEC, 0);
    GF_CHECK(fd >= 0, "cannot write below " << best->path() << ": " << std::strerror(errno));
    return Match{FileDescriptor(fd), best->path(), std::move(best_names)};
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static std::vector<ResultsRoot*>& roots() {
    static std::vector<ResultsRoot*> all;
    return all;
  }
};

namespace {

bool isSymbolicLink(int folder, const std::string& name) {
  struct stat st {};
  return ::fstatat(folder, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && S_ISLNK(st.st_mode);
}

[[noreturn]] void refuseLink(const std::string& wanted, const std::string& link,
                             const std::string& root) {
  throw Error("cannot write " + wanted + ": " + link +
              " is a symbolic link; gaitforge follows no link inside the results folder " + root +
              " (it may have come from elsewhere): remove the link, or name the folder it points "
              "to as the results folder");
}

// The folder `names` leads to from `folder` (shown as `shown`), each name opened without
// following a link; absent ones are created when `create`, else an invalid descriptor says the
// folder is not there. `wanted` is the path the caller asked for, for messages.
FileDescriptor walkDown(FileDescriptor folder, fs::path shown,
                        const std::vector<std::string>& names, bool create,
                        const std::string& wanted, const std::string& root) {
  for (const std::string& name : names) {
    shown /= name;
    constexpr int kFlags = O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC;
    int fd = ::openat(folder.get(), name.c_str(), kFlags);
    if (fd < 0 && errno == ENOENT) {
      if (!create) return FileDescriptor();
      if (::mkdirat(folder.get(), name.c_str(), 0777) != 0 && errno != EEXIST)
        throw Error("cannot create the folder " + shown.string() + ": " + std::strerror(errno));
      fd = ::openat(folder.get(), name.c_str(), kFlags);
    }
    if (fd < 0) {
      const int err = errno;
      if (isSymbolicLink(folder.get(), name)) refuseLink(wanted, shown.string(), root);
      throw Error("cannot write " + wanted + ": " + shown.string() +
                  (err == ENOTDIR ? std::string(" is not a folder")
                                  : std::string(": ") + std::strerror(err)));
    }
    folder = FileDescriptor(fd);
  }
  return folder;
}

// The folder `path` for writing into, created when absent and `create`; an invalid descriptor
// when absent and not `create`. `wanted`: what the caller is writing there, for messages.
FileDescriptor openFolder(const std::string& path, bool create, const std::string& wanted) {
  const std::string named = path.empty() ? "." : path;
  if (auto match = RootRegistry::find(named))
    return walkDown(std::move(match->root), match->root_path, match->names, create, wanted,
                    match->root_path);
  // Below no root: as a plain program would, links followed.
  if (create) {
    std::error_code error;
    fs::create_directories(named, error);
    if (error) throw Error("cannot create the folder " + named + ": " + error.message());
  }
  const int fd = ::open(named.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0 && errno == ENOENT && !create) return FileDescriptor();
  GF_CHECK(fd >= 0, "cannot write in " << named << ": " << std::strerror(errno));
  return FileDescriptor(fd);
}

// The name of the file `path` within its folder; throws when `path` names no file.
std::string fileName(const std::string& path) {
  const std::string name = fs::path(path).filename().string();
  GF_CHECK(!name.empty() && name != "." && name != "..", "cannot write " << path
                                                                         << ": not a file name");
  return name;
}

std::string folderOf(const std::string& path) { return fs::path(path).parent_path().string(); }

// Removes the entry `name` of `folder` (shown as `shown`): a file or link by unlinkat, a folder
// by emptying it first, reached with O_NOFOLLOW so that a link inside is removed, not entered.
// False when there was nothing.
bool removeEntry(int folder, const std::string& name, const std::string& shown) {
  if (::unlinkat(folder, name.c_str(), 0) == 0) return true;
  if (errno == ENOENT) return false;
  if (errno != EISDIR && errno != EPERM)
    throw Error("cannot remove " + shown + ": " + std::strerror(errno));
  FileDescriptor below(
      ::openat(folder, name.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
  GF_CHECK(below.valid(), "cannot remove " << shown << ": " << std::strerror(errno));
  const std::vector<std::string> names = entriesOf(below.get());
  for (const std::string& entry_name : names)
    removeEntry(below.get(), entry_name, (fs::path(shown) / entry_name).string());
  GF_CHECK(::unlinkat(folder, name.c_str(), AT_REMOVEDIR) == 0,
           "cannot remove " << shown << ": " << std::strerror(errno));
  return true;
}

}  // namespace

std::vector<std::string> entriesOf(int folder) {
  const int listed = ::fcntl(folder, F_DUPFD_CLOEXEC, 0);
  DIR* dir = listed >= 0 ? ::fdopendir(listed) : nullptr;
  if (dir == nullptr) {
    const int err = errno;
    if (listed >= 0) ::close(listed);
    throw Error(std::string("cannot list a folder: ") + std::strerror(err));
  }
  std::vector<std::string> names;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (name != "." && name != "..") names.push_back(name);
  }
  ::closedir(dir);
  return names;
}

ResultsRoot::ResultsRoot(const std::string& path, bool create) : path_(path) {
  if (path.empty()) throw InputError("the results folder must be named (got \"\")");
  std::error_code error;
  if (create) fs::create_directories(path, error);
  const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    if (error) throw InputError(path + ": cannot create the results folder: " + error.message());
    if (err == ENOTDIR || (err == ENOENT && !create)) throw InputError(path + ": not a folder");
    throw InputError(path + ": cannot open the results folder: " + std::strerror(err));
  }
  fd_ = FileDescriptor(fd);
  normal_ = matchable(path).string();
  cwd_ = fs::current_path(error).string();
  RootRegistry::add(this);
}

ResultsRoot::~ResultsRoot() { RootRegistry::remove(this); }

FileDescriptor openFolderForWriting(const std::string& path, const std::string& writing) {
  return openFolder(path, /*create=*/true, writing.empty() ? path : writing);
}

FileDescriptor openFileForWriting(const std::string& path, int flags, mode_t mode) {
  const std::string name = fileName(path);
  const FileDescriptor folder = openFolder(folderOf(path), /*create=*/true, path);
  const int fd = ::openat(folder.get(), name.c_str(), flags | O_NOFOLLOW | O_CLOEXEC, mode);
  if (fd < 0) {
    const int err = errno;
    if (isSymbolicLink(folder.get(), name)) {
      const auto match = RootRegistry::find(path);
      refuseLink(path, path, match ? match->root_path : folderOf(path));
    }
    throw Error("cannot write " + path + ": " + std::strerror(err));
  }
  return FileDescriptor(fd);
}

bool removeForWriting(const std::string& path) {
  const std::string name = fileName(path);
  const FileDescriptor folder = openFolder(folderOf(path), /*create=*/false, path);
  if (!folder.valid()) return false;
  return removeEntry(folder.get(), name, path);
}

void renameForWriting(const std::string& from, const std::string& to) {
  const std::string from_name = fileName(from), to_name = fileName(to);
  const FileDescriptor from_folder = openFolder(folderOf(from), /*create=*/true, from);
  const FileDescriptor to_folder = openFolder(folderOf(to), /*create=*/true, to);
  GF_CHECK(::renameat(from_folder.get(), from_name.c_str(), to_folder.get(), to_name.c_str()) == 0,
           "cannot rename " << from << " to " << to << ": " << std::strerror(errno));
}

}  // namespace gaitforge
