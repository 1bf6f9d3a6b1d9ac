#pragma once
// A result too large to hold in memory, written whole or not at all: like writeFileAtomically
// (core/atomic_file.h), but the text arrives piece by piece. The pieces go to a temporary
// DIR/.gaitforge-tmp.<pid>.NAME beside the target (created new, never through a symbolic
// link), which commit() flushes and renames over the target; a writer destroyed before
// commit() (an error, Ctrl-C) removes its temporary, so the target is the previous file or
// none, never part of one.
#include <string>
#include <string_view>

namespace gaitforge {

class AtomicFileWriter {
 public:
  // Creates the target's folder if needed and the temporary; throws Error when it cannot.
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  // Appends `text` (buffered); throws Error when the disk refuses it.
  void write(std::string_view text);
  // Flushes, syncs and renames the temporary over the target; throws Error when it cannot.
  void commit();

 private:
  void flush();

  std::string path_, temp_;
  std::string buffer_;
  int fd_ = -1;
};

}  // namespace gaitforge
