#pragma once
// The progress report of long commands: a bar redrawn in place on a terminal, else a line every
// 10 s (and at the end) for logs.
#include <chrono>
#include <mutex>
#include <string>

namespace doorsim::tools {

class ProgressBar {
 public:
  /// `command` names the lines written to logs ("dataset"), `unit` what is counted ("views").
  ProgressBar(std::string command, std::string unit);
  /// Thread-safe.
  void operator()(int done, int total);

 private:
  std::string command_, unit_;
  bool tty_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace doorsim::tools
