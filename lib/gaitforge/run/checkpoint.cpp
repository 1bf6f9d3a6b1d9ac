#include "gaitforge/run/checkpoint.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"

namespace gaitforge {

namespace {

constexpr const char* kMagic = "gaitforge checkpoint 1";
constexpr const char* kHeaderEnd = "---";

// A double in hexadecimal without the 0x ("1.8p-1", "-0p+0", "inf", "nan"), appended to
// `out`: std::from_chars reads back the same bits, and both are an order of magnitude faster
// than printf's %a and strtod.
void appendHex(std::string& out, double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::hex);
  out.append(buffer, result.ptr);
}

bool parseHex(std::string_view token, double& out) {
  if (token.empty()) return false;
  const auto result =
      std::from_chars(token.data(), token.data() + token.size(), out, std::chars_format::hex);
  return result.ec == std::errc() && result.ptr == token.data() + token.size();
}

// The space-separated words of a line.
std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t pos = 0;
  while (pos < line.size()) {
    const std::size_t end = std::min(line.find(' ', pos), line.size());
    if (end > pos) out.push_back(line.substr(pos, end - pos));
    pos = end + 1;
  }
  return out;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// The lines of one batch, without its checksum line.
std::string batchText(const std::vector<std::vector<double>>& batch,
                      const std::vector<Evaluation>& outcomes) {
  std::string text = fmt::format("batch {}\n", batch.size());
  for (std::size_t i = 0; i < batch.size(); ++i) {
    // "0" or "1" (failed); with objectives "0:K", the K objectives after the fitness; with a
    // constraint violation "0:K:c", the violation after them (journals without one still read).
    const Evaluation& e = outcomes[i];
    const bool violation = e.constraint_violation != 0.0;
    text += e.failed ? '1' : '0';
    if (!e.objectives.empty() || violation) text += fmt::format(":{}", e.objectives.size());
    if (violation) text += ":c";
    text += ' ';
    appendHex(text, e.fitness);
    for (double o : e.objectives) {
      text += ' ';
      appendHex(text, o);
    }
    if (violation) {
      text += ' ';
      appendHex(text, e.constraint_violation);
    }
    for (double g : batch[i]) {
      text += ' ';
      appendHex(text, g);
    }
    text += '\n';
  }
  return text;
}

void writeAll(int fd, const std::string& text, const std::string& path) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;  // Ctrl-C arrived mid-write: keep writing
      throw Error("cannot write " + path + ": " + std::strerror(errno));
    }
    written += static_cast<std::size_t>(n);
  }
}

}  // namespace

std::string fingerprint(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

const std::string& programFingerprint() {
  static const std::string value = [] {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    GF_CHECK(in, "cannot read this program's own executable (/proc/self/exe)");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return fingerprint(bytes.str());
  }();
  return value;
}

long JournalContents::evaluations() const {
  long n = 0;
  for (const auto& b : batches) n += static_cast<long>(b.size());
  return n;
}

JournalContents readJournal(const std::string& path, bool header_only) {
  const std::string text = readTextFile(path, "checkpoint");
  JournalContents out;
  std::size_t pos = 0;
  // The next whole line (without its newline) from `pos`, or false at a torn end.
  auto nextLine = [&](std::string_view& line) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) return false;
    line = std::string_view(text).substr(pos, end - pos);
    pos = end + 1;
    return true;
  };
  std::string_view line;
  if (!nextLine(line) || line != kMagic)
    throw InputError(path, 1, 0, std::string("not a gaitforge checkpoint (its first line is not '") +
                                     kMagic + "')");
  for (;;) {
    if (!nextLine(line)) return out;  // a torn header: nothing to replay
    if (line == kHeaderEnd) break;
    const std::size_t space = line.find(' ');
    if (space == std::string::npos) return out;
    out.identity.emplace_back(std::string(line.substr(0, space)),
                              std::string(line.substr(space + 1)));
  }
  out.valid_bytes = pos;
  if (header_only) return out;

  // Batches, until the first that is torn or does not add up.
  for (;;) {
    const std::size_t batch_start = pos;
    if (!nextLine(line)) return out;
    const std::vector<std::string_view> head = words(line);
    if (head.size() != 2 || head[0] != "batch") return out;
    long count = 0;
    const auto parsed = std::from_chars(head[1].data(), head[1].data() + head[1].size(), count);
    if (parsed.ec != std::errc() || parsed.ptr != head[1].data() + head[1].size() || count <= 0)
      return out;
    std::vector<std::vector<double>> batch;
    std::vector<Evaluation> outcomes;
    for (long i = 0; i < count; ++i) {
      if (!nextLine(line)) return out;
      const std::vector<std::string_view> cells = words(line);
      if (cells.size() < 2 || cells[0].empty() || (cells[0][0] != '0' && cells[0][0] != '1'))
        return out;
      Evaluation e;
      e.failed = cells[0][0] == '1';
      std::size_t objective_count = 0;
      bool violation = false;
      if (cells[0].size() > 1) {
        std::string_view k = cells[0].substr(2);
        if (k.size() >= 2 && k.substr(k.size() - 2) == ":c") {
          violation = true;
          k.remove_suffix(2);
        }
        const auto read = std::from_chars(k.data(), k.data() + k.size(), objective_count);
        if (cells[0][1] != ':' || read.ec != std::errc() || read.ptr != k.data() + k.size() ||
            (objective_count == 0 && !violation) ||
            objective_count + (violation ? 1 : 0) > cells.size() - 2)
          return out;
      }
      if (!parseHex(cells[1], e.fitness)) return out;
      e.objectives.resize(objective_count);
      for (std::size_t o = 0; o < objective_count; ++o)
        if (!parseHex(cells[2 + o], e.objectives[o])) return out;
      if (violation && !parseHex(cells[2 + objective_count], e.constraint_violation)) return out;
      const std::size_t first_gene = 2 + objective_count + (violation ? 1 : 0);
      std::vector<double> genes(cells.size() - first_gene);
      for (std::size_t g = 0; g < genes.size(); ++g)
        if (!parseHex(cells[g + first_gene], genes[g])) return out;
      batch.push_back(std::move(genes));
      outcomes.push_back(e);
    }
    const std::string body = text.substr(batch_start, pos - batch_start);
    if (!nextLine(line) || line != "sum " + fingerprint(body)) return out;
    out.batches.push_back(std::move(batch));
    out.outcomes.push_back(std::move(outcomes));
    out.valid_bytes = pos;
  }
}

std::string identityMismatch(const CheckpointIdentity& journal,
                             const CheckpointIdentity& identity) {
  for (const auto& [key, value] : identity) {
    const std::string* found = nullptr;
    for (const auto& entry : journal)
      if (entry.first == key) found = &entry.second;
    if (found == nullptr) return "it records no " + key;
    if (*found != value && key == "program")
      return "it was written by another build of gaitforge (program " + *found +
             ", this one is " + value + "), whose fitness values need not be this build's";
    if (*found != value)
      return "it was written for " + key + " " + *found + ", this run's is " + value;
  }
  return "";
}

void refuseForeignJournal(const std::string& path, const JournalContents& journal,
                          const CheckpointIdentity& identity) {
  const std::string why = identityMismatch(journal.identity, identity);
  if (!why.empty())
    throw InputError(path, 0, 0,
                     "this checkpoint does not belong to the run being resumed: " + why +
                         "; resume with the study and budget that wrote it, or run without "
                         "--resume to start the run over");
}

CheckpointedProblem::CheckpointedProblem(Problem& inner, std::string path,
                                         CheckpointIdentity identity, bool resume,
                                         const std::atomic<bool>* stop)
    : inner_(inner), path_(std::move(path)), stop_(stop) {
  namespace fs = std::filesystem;
  if (resume && fs::exists(path_)) {
    journal_ = readJournal(path_);
    if (journal_.valid_bytes > 0) refuseForeignJournal(path_, journal_, identity);
  }
  if (journal_.valid_bytes == 0) {
    // A new journal (or one whose header was torn): the header goes down whole, atomically.
    journal_ = JournalContents{};
    std::string header = std::string(kMagic) + "\n";
    for (const auto& [key, value] : identity) header += key + " " + value + "\n";
    header += std::string(kHeaderEnd) + "\n";
    writeFileAtomically(path_, header);
    journal_.identity = std::move(identity);
    journal_.valid_bytes = header.size();
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND);
  GF_CHECK(fd_ >= 0, "cannot open " << path_ << ": " << std::strerror(errno));
  // A torn last batch is cut off, so that the next one appends after whole batches.
  if (::ftruncate(fd_, static_cast<off_t>(journal_.valid_bytes)) != 0) {
    const int err = errno;
    ::close(fd_);
    throw Error("cannot truncate " + path_ + ": " + std::strerror(err));
  }
  last_sync_ = std::chrono::steady_clock::now();
}

CheckpointedProblem::~CheckpointedProblem() {
  if (fd_ >= 0) ::close(fd_);
}

std::vector<Evaluation> CheckpointedProblem::evaluate(
    const std::vector<std::vector<double>>& batch) {
  if (replaying()) {
    const auto& recorded = journal_.batches[next_];
    bool same = recorded.size() == batch.size();
    for (std::size_t i = 0; same && i < batch.size(); ++i) same = sameBits(recorded[i], batch[i]);
    if (!same)
      throw ProblemBroken(path_ + ": batch " + std::to_string(next_ + 1) +
                          " of the checkpoint differs from what the optimizer asks now: the "
                          "program or its settings changed since it was written; run without "
                          "--resume to start the run over");
    replayed_ += static_cast<long>(batch.size());
    return journal_.outcomes[next_++];
  }
  std::vector<Evaluation> outcomes = inner_.evaluate(batch);
  // Ctrl-C during the batch may have cut evaluations short: those are not outcomes to keep.
  if (stop_ == nullptr || !stop_->load()) append(batch, outcomes);
  return outcomes;
}

void CheckpointedProblem::append(const std::vector<std::vector<double>>& batch,
                                 const std::vector<Evaluation>& outcomes) {
  if (fd_ < 0 || outcomes.size() != batch.size()) return;
  const std::string body = batchText(batch, outcomes);
  writeAll(fd_, body + "sum " + fingerprint(body) + "\n", path_);
  // The kernel keeps what was written when the process is killed; a sync (at most one a
  // second, cheap against any simulation) bounds what a crash of the machine can lose.
  const auto now = std::chrono::steady_clock::now();
  if (now - last_sync_ >= std::chrono::seconds(1)) {
    ::fdatasync(fd_);
    last_sync_ = now;
  }
}

void CheckpointedProblem::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::error_code ignored;
  std::filesystem::remove(path_, ignored);
}

}  // namespace gaitforge
