#include "progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace doorsim::tools {

ProgressBar::ProgressBar(std::string command, std::string unit)
    : command_(std::move(command)), unit_(std::move(unit)), tty_(isatty(fileno(stderr))),
      last_(std::chrono::steady_clock::now()) {}

void ProgressBar::operator()(int done, int total) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    const int width = 40, filled = total ? width * done / total : width;
    std::fprintf(stderr, "\r[%s%s] %d/%d %s", std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
                 done, total, unit_.c_str());
    if (done == total) std::fprintf(stderr, "\n");
  } else if (done == total || now - last_ > std::chrono::seconds(10)) {
    std::fprintf(stderr, "doorsim: %s: %d/%d %s\n", command_.c_str(), done, total, unit_.c_str());
    last_ = now;
  }
}

}  // namespace doorsim::tools
