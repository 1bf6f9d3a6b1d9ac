#include "gaitforge/core/text_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

// Longer than the reader's 64 KiB buffer, with a NUL and CR LF: every byte comes back.
TEST(TextFile, ReadsEveryByteOfAFileLongerThanOneBuffer) {
  std::string content;
  for (int i = 0; i < 100000; ++i) content += static_cast<char>('a' + i % 26);
  content += std::string("\0\r\nend", 6);
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "gaitforge-text-file-test.bin";
  { std::ofstream(path, std::ios::binary) << content; }
  const std::string read = readTextFile(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(read.size(), content.size());
  EXPECT_EQ(read, content);
}

TEST(TextFile, AMissingFileNamesItsPathWhatItIsAndWhy) {
  const std::string path = "/nonexistent-dir/no-such-handover.json";
  try {
    readTextFile(path, "hand-over file");
    FAIL() << "no error for a missing file";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_EQ(error.message(), "cannot read hand-over file: No such file or directory");
  }
}

TEST(TextFile, ADirectoryIsRefusedNotReadAsEmpty) {
  try {
    readTextFile(std::filesystem::temp_directory_path().string());
    FAIL() << "a directory read as a file";
  } catch (const InputError& error) {
    EXPECT_EQ(error.message(), "cannot read file: Is a directory");
  }
}

// /dev/zero would be read forever and a FIFO would block the open: both are refused at once.
TEST(TextFile, ADeviceOrAFifoIsRefusedWithoutReading) {
  try {
    readTextFile("/dev/zero", "study file");
    FAIL() << "/dev/zero was read";
  } catch (const InputError& error) {
    EXPECT_EQ(error.message(), "cannot read study file: not a regular file");
  }
  const std::string fifo =
      (std::filesystem::temp_directory_path() / ("gaitforge-fifo-" + std::to_string(::getpid())))
          .string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(readTextFile(fifo), InputError);
  std::filesystem::remove(fifo);
}

TEST(TextFile, AFileOverTheLimitIsRefused) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("gaitforge-big-" + std::to_string(::getpid())))
          .string();
  std::ofstream(path) << std::string(2000, 'x');
  EXPECT_EQ(readTextFile(path, "file", 2000).size(), 2000u);
  try {
    readTextFile(path, "study file", 1999);
    FAIL() << "a file over the limit was read";
  } catch (const InputError& error) {
    EXPECT_EQ(error.message(),
              "cannot read study file: 2000 bytes, more than the 1999 accepted for it");
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace gaitforge
