#include "gaitforge/report/gnuplot.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/results_root.h"
#include "gaitforge/core/subprocess.h"

namespace gaitforge {

namespace fs = std::filesystem;

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string gnuplotLiteral(const std::string& text) {
  std::string shown = text;
  if (shown.size() > kMaxLabelBytes) {
    std::size_t cut = kMaxLabelBytes;
    // Not inside a UTF-8 character: continuation bytes are 10xxxxxx.
    while (cut > 0 && (static_cast<unsigned char>(shown[cut]) & 0xC0) == 0x80) --cut;
    shown = shown.substr(0, cut) + "...";
  }
  std::string out = "'";
  for (const char c : shown) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7F) out += '?';
    else if (c == '\'') out += "''";
    else out += c;
  }
  return out + "'";
}

void checkDrawnCount(std::size_t count, std::size_t bound, const std::string& what,
                     const std::string& where) {
  if (count > bound)
    throw InputError(fmt::format("{}: {} {}; a figure draws at most {}", where, count, what,
                                 bound));
}

std::string gnuplotColumn(std::size_t index) { return fmt::format("column({})", index + 1); }

namespace {

// The temporary gnuplot writes into, removed unless it became the image.
class TemporaryImage {
 public:
  explicit TemporaryImage(const fs::path& image)
      : path_(image.parent_path() / temporaryNameFor(image.filename().string())) {
    // Created here, new (O_EXCL) and not through a link (O_NOFOLLOW), reached from the results
    // root without following a linked folder (core/results_root.h): gnuplot then opens a
    // regular file of ours, never one a link planted on the way points to.
    try {
      openFileForWriting(path_.string(), O_WRONLY | O_CREAT | O_EXCL);
    } catch (const Error& e) {
      throw Error("plot: cannot create the temporary image " + path_.string() + ": " + e.what());
    }
  }
  ~TemporaryImage() {
    if (kept_) return;
    try {
      removeForWriting(path_.string());
    } catch (const Error&) {
      // Nothing of ours to remove where the way there is no longer ours.
    }
  }
  TemporaryImage(const TemporaryImage&) = delete;
  TemporaryImage& operator=(const TemporaryImage&) = delete;

  const fs::path& path() const { return path_; }

  // Renames it over `image`: a link there is replaced, not followed.
  void keepAs(const fs::path& image) {
    struct stat drawn {};
    if (::lstat(path_.c_str(), &drawn) != 0 || !S_ISREG(drawn.st_mode) || drawn.st_size == 0)
      throw Error("plot: gnuplot wrote no image " + image.string());
    renameForWriting(path_.string(), image.string());
    kept_ = true;
  }

 private:
  fs::path path_;
  bool kept_ = false;
};

}  // namespace

void runGnuplot(const fs::path& image, const std::string& body, int width, int height,
                const std::string& terminal, const std::atomic<bool>* stop) {
  if (stop != nullptr && stop->load()) throw DrawingStopped();
  fs::path script = image;
  script.replace_extension(".gp");
  const std::string name = image.filename().string();
  // noenhanced: labels from data are drawn as they are (no `_` subscripts, `@` or `{}`).
  // Comment characters off: a header cell starting with '#' would make gnuplot take the first
  // row of numbers for the header.
  const std::string text = fmt::format(
      "set terminal {} size {},{} font 'DejaVu Sans,10'\nset termoption noenhanced\n"
      "# gaitforge draws into a temporary file it names as ARG1; run by hand, this draws {}\n"
      "set output (ARGC > 0 ? ARG1 : {})\n"
      "set datafile separator ','\nset datafile columnheaders\nset datafile commentschars ''\n"
      "set key outside right top\nset grid\n{}",
      terminal, width, height, name, gnuplotLiteral(name), body);
  writeFileAtomically(script.string(), text);

  TemporaryImage drawn(image);
  // In the figure's folder, so that the script's file names are those beside it. The names
  // here are ours (fitness.png, ...), never from data; gnuplot would take an output name
  // starting with '|' for a command, and the temporary's starts with '.'.
  const ProgramResult result =
      runProgram({"gnuplot", "-c", script.filename().string(), drawn.path().filename().string()},
                 {image.parent_path(), stop});
  if (result.stopped) throw DrawingStopped();
  if (!result.started) {
    if (result.start_error == ENOENT)
      throw Error("plot: gnuplot is not installed (Debian package gnuplot-nox; scripts/setup.sh "
                  "installs it)");
    throw Error("plot: cannot start gnuplot: " + std::string(std::strerror(result.start_error)));
  }
  if (result.exit_status != 0)
    throw Error("plot: gnuplot failed on " + script.string() + ":\n" + result.output);
  drawn.keepAs(image);
}

}  // namespace gaitforge
