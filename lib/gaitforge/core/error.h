#pragma once
// Errors. InputError is for what a user wrote (study files, command line): it carries where
// (file, line, column) so the message can point at it. Error is for everything else that a
// caller may want to catch. assert() stays for internal invariants only.
#include <sstream>
#include <stdexcept>
#include <string>

namespace gaitforge {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A problem in user input. what() is the full one-line message: "file:line:column: message".
class InputError : public Error {
 public:
  InputError(std::string file, int line, int column, std::string message)
      : Error(format(file, line, column, message)),
        file_(std::move(file)), line_(line), column_(column), message_(std::move(message)) {}
  explicit InputError(std::string message) : InputError("", 0, 0, std::move(message)) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }      // 0 when unknown
  int column() const { return column_; }  // 0 when unknown
  const std::string& message() const { return message_; }

 private:
  static std::string format(const std::string& file, int line, int column,
                            const std::string& message) {
    std::ostringstream out;
    if (!file.empty()) {
      out << file;
      if (line > 0) out << ':' << line;
      if (column > 0) out << ':' << column;
      out << ": ";
    }
    out << message;
    return out.str();
  }
  std::string file_;
  int line_;
  int column_;
  std::string message_;
};

}  // namespace gaitforge

// Throws gaitforge::Error with the streamed message when cond is false.
// Usage: GF_CHECK(length > 0, "link length must be positive, got " << length);
#define GF_CHECK(cond, msg)                                 \
  do {                                                      \
    if (!(cond)) {                                          \
      std::ostringstream gf_check_stream_;                  \
      gf_check_stream_ << msg;                              \
      throw ::gaitforge::Error(gf_check_stream_.str());     \
    }                                                       \
  } while (0)
