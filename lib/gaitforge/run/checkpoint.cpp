#include "gaitforge/run/checkpoint.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/error.h"
#include "gaitforge/core/results_root.h"

namespace gaitforge {

namespace {

// Version 1 (up to 5f9e2a7) wrote each evaluation's genes in hexadecimal; version 2 writes
// their fingerprint. Both are read; only version 2 is written.
constexpr const char* kMagicGenes = "gaitforge checkpoint 1";
constexpr const char* kMagic = "gaitforge checkpoint 2";
constexpr const char* kHeaderEnd = "---";
// Longer lines end what is read, as a damaged batch does: a version-1 line of 1000 genes is
// about 23 kB, a version-2 line under a hundred bytes (more with many objectives).
constexpr std::size_t kMaxLineBytes = std::size_t(16) << 20;

// 64-bit FNV-1a, fed piece by piece.
class Fnv1a {
 public:
  void add(std::string_view bytes) {
    for (unsigned char c : bytes) {
      h_ ^= c;
      h_ *= 1099511628211ULL;
    }
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 14695981039346656037ULL;
};

std::string hex16(std::uint64_t x) { return fmt::format("{:016x}", x); }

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

bool parseFingerprint(std::string_view token, std::uint64_t& out) {
  if (token.size() != 16) return false;
  const auto result = std::from_chars(token.data(), token.data() + token.size(), out, 16);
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

// The lines of one batch, without its checksum line.
std::string batchText(const std::vector<std::uint64_t>& genes,
                      const std::vector<Evaluation>& outcomes) {
  std::string text = fmt::format("batch {}\n", genes.size());
  for (std::size_t i = 0; i < genes.size(); ++i) {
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
    text += ' ';
    text += hex16(genes[i]);
    text += '\n';
  }
  return text;
}

// A batch with its checksum line, as it is appended.
std::string sealedBatch(const std::vector<std::uint64_t>& genes,
                        const std::vector<Evaluation>& outcomes) {
  const std::string body = batchText(genes, outcomes);
  Fnv1a sum;
  sum.add(body);
  return body + "sum " + hex16(sum.value()) + "\n";
}

std::string headerText(const CheckpointIdentity& identity) {
  std::string header = std::string(kMagic) + "\n";
  for (const auto& [key, value] : identity) header += key + " " + value + "\n";
  return header + kHeaderEnd + "\n";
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

// The journal's file, opened to read without following a symbolic link (a journal is never a
// link: it was written in its run folder), read line by line in bounded memory: a journal of
// version 1 could hold gigabytes.
class JournalFile {
 public:
  explicit JournalFile(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd_ < 0) {
      const int err = errno;
      throw InputError(path, 0, 0,
                       err == ELOOP ? std::string("cannot read checkpoint: it is a symbolic link, "
                                                  "which a checkpoint is never")
                                    : "cannot read checkpoint: " + std::string(std::strerror(err)));
    }
    struct stat info {};
    if (::fstat(fd_, &info) != 0 || !S_ISREG(info.st_mode)) {
      ::close(fd_);
      throw InputError(path, 0, 0, "cannot read checkpoint: not a regular file");
    }
  }
  ~JournalFile() { ::close(fd_); }
  JournalFile(const JournalFile&) = delete;
  JournalFile& operator=(const JournalFile&) = delete;

  // The next whole line, without its newline; false at the end, at a torn last line (no
  // newline) or at a line longer than kMaxLineBytes. The view lasts until the next call.
  bool next(std::string_view& line) {
    for (;;) {
      const std::size_t end = buffer_.find('\n', start_);
      if (end != std::string::npos) {
        line = std::string_view(buffer_).substr(start_, end - start_);
        consumed_ += end + 1 - start_;
        start_ = end + 1;
        return true;
      }
      if (eof_ || buffer_.size() - start_ > kMaxLineBytes) return false;
      buffer_.erase(0, start_);
      start_ = 0;
      const std::size_t have = buffer_.size();
      buffer_.resize(have + kChunk);
      ssize_t n;
      do n = ::read(fd_, buffer_.data() + have, kChunk);
      while (n < 0 && errno == EINTR);
      if (n < 0) {
        const int err = errno;
        throw InputError(path_, 0, 0, "cannot read checkpoint: " + std::string(std::strerror(err)));
      }
      buffer_.resize(have + static_cast<std::size_t>(n));
      eof_ = n == 0;
    }
  }
  // The bytes up to and including the last line returned.
  std::size_t consumed() const { return consumed_; }

 private:
  static constexpr std::size_t kChunk = std::size_t(1) << 20;
  std::string path_;
  int fd_ = -1;
  std::string buffer_;
  std::size_t start_ = 0;
  std::size_t consumed_ = 0;
  bool eof_ = false;
};

// One evaluation's line of a batch: its outcome into `e`, its genes' fingerprint into `genes`
// (version 2: written; version 1: computed from the genes written). False if it is not one.
bool parseEvaluation(std::string_view line, int version, Evaluation& e, std::uint64_t& genes,
                     std::vector<double>& scratch) {
  const std::vector<std::string_view> cells = words(line);
  if (cells.size() < 2 || cells[0].empty() || (cells[0][0] != '0' && cells[0][0] != '1'))
    return false;
  e = Evaluation();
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
      return false;
  }
  if (!parseHex(cells[1], e.fitness)) return false;
  e.objectives.resize(objective_count);
  for (std::size_t o = 0; o < objective_count; ++o)
    if (!parseHex(cells[2 + o], e.objectives[o])) return false;
  if (violation && !parseHex(cells[2 + objective_count], e.constraint_violation)) return false;
  const std::size_t first_gene = 2 + objective_count + (violation ? 1 : 0);
  if (version == 2)
    return cells.size() == first_gene + 1 && parseFingerprint(cells[first_gene], genes);
  scratch.resize(cells.size() - first_gene);
  for (std::size_t g = 0; g < scratch.size(); ++g)
    if (!parseHex(cells[g + first_gene], scratch[g])) return false;
  genes = geneFingerprint(scratch);
  return true;
}

// "1 GiB" and the like, for the limit's messages.
std::string describeBytes(std::uint64_t bytes) {
  const char* const units[] = {"bytes", "KiB", "MiB", "GiB", "TiB"};
  int unit = 0;
  double value = static_cast<double>(bytes);
  while (value >= 1024 && unit < 4) {
    value /= 1024;
    ++unit;
  }
  return unit == 0 ? fmt::format("{} bytes", bytes) : fmt::format("{:.4g} {}", value, units[unit]);
}

}  // namespace

std::string fingerprint(const std::string& text) {
  Fnv1a h;
  h.add(text);
  return hex16(h.value());
}

std::uint64_t geneFingerprint(const std::vector<double>& genes) {
  // Each gene's bit pattern through splitmix64's finalizer (a bijection), folded in by
  // multiplication with an odd constant (a bijection too): one differing gene always changes
  // the fingerprint, and any other change does except with chance 2^-64.
  const auto mix = [](std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  std::uint64_t h = mix(genes.size() + 0x9e3779b97f4a7c15ULL);
  for (double g : genes) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &g, sizeof bits);
    h = (h ^ mix(bits)) * 0x100000001b3ULL;
  }
  return mix(h);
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

std::uint64_t journalLimit() {
  const char* text = std::getenv(kJournalLimitVariable);
  if (text == nullptr || *text == '\0') return kDefaultJournalLimit;
  const std::string_view written(text);
  std::uint64_t number = 0;
  const auto parsed = std::from_chars(written.data(), written.data() + written.size(), number);
  const std::string_view suffix = written.substr(parsed.ptr - written.data());
  std::uint64_t unit = 0;
  if (suffix.empty()) unit = 1;
  else if (suffix == "KiB") unit = std::uint64_t(1) << 10;
  else if (suffix == "MiB") unit = std::uint64_t(1) << 20;
  else if (suffix == "GiB") unit = std::uint64_t(1) << 30;
  else if (suffix == "TiB") unit = std::uint64_t(1) << 40;
  if (parsed.ec != std::errc() || parsed.ptr == written.data() || unit == 0 || number == 0 ||
      number > UINT64_MAX / unit)
    throw InputError(std::string(kJournalLimitVariable) + "=" + std::string(written) +
                     ": the checkpoint journal's limit must be a whole number of bytes above 0, "
                     "alone or followed by KiB, MiB, GiB or TiB (default 1GiB)");
  return number * unit;
}

long JournalContents::evaluations() const {
  long n = 0;
  for (const auto& b : batches) n += static_cast<long>(b.size());
  return n;
}

JournalContents readJournal(const std::string& path, bool header_only) {
  JournalFile file(path);
  JournalContents out;
  std::string_view line;
  const bool whole = file.next(line);
  if (whole && line == kMagic) {
    out.version = 2;
  } else if (whole && line == kMagicGenes) {
    out.version = 1;
  } else {
    throw InputError(path, 1, 0,
                     std::string("not a gaitforge checkpoint (its first line is neither '") +
                         kMagic + "' nor '" + kMagicGenes + "')");
  }
  for (;;) {
    if (!file.next(line)) return out;  // a torn header: nothing to replay
    if (line == kHeaderEnd) break;
    const std::size_t space = line.find(' ');
    if (space == std::string::npos) return out;
    out.identity.emplace_back(std::string(line.substr(0, space)),
                              std::string(line.substr(space + 1)));
  }
  out.valid_bytes = file.consumed();
  if (header_only) return out;

  // Batches, until the first that is torn or does not add up. The checksum covers a batch's
  // lines as written, so it is summed while they are read.
  std::vector<double> scratch;
  for (;;) {
    Fnv1a sum;
    if (!file.next(line)) return out;
    sum.add(line);
    sum.add("\n");
    const std::vector<std::string_view> head = words(line);
    if (head.size() != 2 || head[0] != "batch") return out;
    long count = 0;
    const auto parsed = std::from_chars(head[1].data(), head[1].data() + head[1].size(), count);
    if (parsed.ec != std::errc() || parsed.ptr != head[1].data() + head[1].size() || count <= 0)
      return out;
    std::vector<std::uint64_t> genes;
    std::vector<Evaluation> outcomes;
    for (long i = 0; i < count; ++i) {
      if (!file.next(line)) return out;
      sum.add(line);
      sum.add("\n");
      Evaluation e;
      std::uint64_t fingerprint = 0;
      if (!parseEvaluation(line, out.version, e, fingerprint, scratch)) return out;
      genes.push_back(fingerprint);
      outcomes.push_back(std::move(e));
    }
    if (!file.next(line) || line != "sum " + hex16(sum.value())) return out;
    out.batches.push_back(std::move(genes));
    out.outcomes.push_back(std::move(outcomes));
    out.valid_bytes = file.consumed();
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
                                         const std::atomic<bool>* stop,
                                         std::uint64_t limit_bytes)
    : inner_(inner), path_(std::move(path)), stop_(stop), limit_bytes_(limit_bytes) {
  namespace fs = std::filesystem;
  std::error_code ignored;
  if (resume && fs::exists(fs::symlink_status(path_, ignored))) {
    journal_ = readJournal(path_);
    if (journal_.valid_bytes > 0) refuseForeignJournal(path_, journal_, identity);
  }
  if (journal_.valid_bytes == 0) {
    // A new journal (or one whose header was torn): the header goes down whole, atomically.
    journal_ = JournalContents{};
    const std::string header = headerText(identity);
    writeFileAtomically(path_, header);
    journal_.identity = std::move(identity);
    journal_.version = 2;
    journal_.valid_bytes = header.size();
  } else if (journal_.version == 1) {
    // A journal of genes (an older build's): written again as fingerprints, whole and
    // atomically, so that the batches this run appends are of one version with it.
    std::string text = headerText(journal_.identity);
    for (std::size_t b = 0; b < journal_.batches.size(); ++b)
      text += sealedBatch(journal_.batches[b], journal_.outcomes[b]);
    writeFileAtomically(path_, text);
    journal_.version = 2;
    journal_.valid_bytes = text.size();
  }
  // Reached from the results root without following a link (core/results_root.h).
  fd_ = openFileForWriting(path_, O_WRONLY | O_APPEND).release();
  // A torn last batch is cut off, so that the next one appends after whole batches.
  if (::ftruncate(fd_, static_cast<off_t>(journal_.valid_bytes)) != 0) {
    const int err = errno;
    ::close(fd_);
    throw Error("cannot truncate " + path_ + ": " + std::strerror(err));
  }
  bytes_ = journal_.valid_bytes;
  journaled_ = journal_.evaluations();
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
    for (std::size_t i = 0; same && i < batch.size(); ++i)
      same = recorded[i] == geneFingerprint(batch[i]);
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
  std::vector<std::uint64_t> genes;
  genes.reserve(batch.size());
  for (const auto& x : batch) genes.push_back(geneFingerprint(x));
  const std::string text = sealedBatch(genes, outcomes);
  // Past the limit the run ends, its journal whole up to the batch before: a resume with a
  // higher limit continues it.
  if (bytes_ + text.size() > limit_bytes_)
    throw ProblemBroken(
        path_ + ": the checkpoint journal would pass its limit of " +
        describeBytes(limit_bytes_) + " with this batch (it holds " +
        std::to_string(journaled_) + " evaluations in " + describeBytes(bytes_) +
        "); the run stops here, its checkpoint kept. To go on, set " + kJournalLimitVariable +
        " higher (e.g. " + kJournalLimitVariable + "=4GiB) and run again with --resume");
  writeAll(fd_, text, path_);
  bytes_ += text.size();
  journaled_ += static_cast<long>(batch.size());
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
  try {
    removeForWriting(path_);
  } catch (const Error&) {
    // A journal no longer reachable without a link is not ours to remove.
  }
}

}  // namespace gaitforge
