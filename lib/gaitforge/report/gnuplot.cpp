#include "gaitforge/report/gnuplot.h"

#include <algorithm>
#include <cstdio>

#include <fmt/format.h>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/error.h"

namespace gaitforge {

namespace fs = std::filesystem;

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string gnuplotLiteral(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string gnuplotQuoted(std::string text) {
  std::replace(text.begin(), text.end(), '_', ' ');
  return gnuplotLiteral(text);
}

void runGnuplot(const fs::path& png, const std::string& body, int width, int height,
                const std::string& terminal) {
  fs::path script = png;
  script.replace_extension(".gp");
  const std::string text =
      fmt::format("set terminal {} size {},{} font \"DejaVu Sans,10\"\nset output {}\n"
                  "set datafile separator \",\"\nset datafile columnheaders\n"
                  "set key outside right top\nset grid\n{}",
                  terminal, width, height, gnuplotLiteral(png.filename().string()), body);
  writeFileAtomically(script.string(), text);
  // Run in the figure's folder so the script's relative file names work when re-run there.
  const std::string command = fmt::format("cd '{}' && gnuplot '{}' 2>&1",
                                          png.parent_path().string(), script.filename().string());
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw Error("plot: cannot start gnuplot");
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  if (status != 0) {
    if (output.find("not found") != std::string::npos)
      throw Error("plot: gnuplot is not installed (Debian package gnuplot-nox; scripts/setup.sh "
                  "installs it)");
    throw Error("plot: gnuplot failed on " + script.string() + ":\n" + output);
  }
  if (!fs::exists(png) || fs::file_size(png) == 0)
    throw Error("plot: gnuplot wrote no image " + png.string());
}

}  // namespace gaitforge
