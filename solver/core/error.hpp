// Errors that reach the user carry a category (mapped to a documented exit code) and a
// message naming the file, key or line at fault.
#pragma once
#include <stdexcept>
#include <string>

namespace hydem {

enum class ExitCode : int {
  ok = 0,
  runtime = 1,      // unexpected failure
  bad_input = 2,    // scene, state or text file rejected (names file and key/line)
  io = 3,           // a file could not be read or written
  unstable = 4,     // numerical guard tripped (non-finite value, overlap watchdog)
  interrupted = 130 // SIGINT/SIGTERM: checkpoint written, run can be resumed
};

class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& msg) : std::runtime_error(msg), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

// Bad input: "<file>: <key>: <what is wrong> (allowed: <range>)".
inline Error input_error(const std::string& file, const std::string& key, const std::string& what) {
  std::string m = file;
  if (!key.empty()) m += ": " + key;
  m += ": " + what;
  return Error(ExitCode::bad_input, m);
}

inline Error io_error(const std::string& file, const std::string& what) {
  return Error(ExitCode::io, file + ": " + what);
}

}  // namespace hydem
