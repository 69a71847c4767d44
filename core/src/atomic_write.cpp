#include "doorsim/core/atomic_write.h"

#include "doorsim/core/input_error.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <atomic>
#include <fstream>
#include <stdexcept>
#include <string>

namespace doorsim {

namespace {

// fsync of a file or folder by path; a failure is an exception naming what was synced.
void sync_path(const std::filesystem::path& p, bool directory) {
  const int fd = ::open(p.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open " + p.string() + " to sync it: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw std::runtime_error("fsync of " + p.string() + " failed: " + std::strerror(err));
}

}  // namespace

void sync_file(const std::filesystem::path& file) { sync_path(file, false); }
void sync_directory(const std::filesystem::path& dir) { sync_path(dir.empty() ? std::filesystem::path(".") : dir, true); }

void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path&)>& write) {
  namespace fs = std::filesystem;
  static std::atomic<unsigned> counter{0};
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(path.string(), "", "", "cannot create its folder: " + ec.message());
  const fs::path tmp = dir / (".tmp-" + std::to_string(::getpid()) + "-" +
                              std::to_string(counter.fetch_add(1)) + "-" +
                              path.filename().string());
  try {
    write(tmp);
    if (!fs::exists(tmp)) throw std::runtime_error("writer produced no file");
    // Durable, not only atomic: the bytes reach the disk before the rename publishes them, and
    // the rename itself (the folder's entry) reaches it before we go on, so a power cut or a
    // kill -9 leaves either the old file or the whole new one, never an empty or torn one.
    sync_file(tmp);
    fs::rename(tmp, path);
    sync_directory(dir);
  } catch (const std::exception& e) {
    fs::remove(tmp, ec);
    throw InputError(path.string(), "", "", std::string("cannot write: ") + e.what());
  }
}

int remove_orphan_temporaries(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  int removed = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(".tmp-", 0) != 0) continue;
    // .tmp-PID-N-name: the writer's process id; a live process may still be writing it.
    const std::size_t dash = name.find('-', 5);
    if (dash == std::string::npos) continue;
    pid_t pid = 0;
    try {
      pid = static_cast<pid_t>(std::stol(name.substr(5, dash - 5)));
    } catch (const std::exception&) {
      continue;
    }
    if (pid <= 0 || (::kill(pid, 0) == 0 || errno == EPERM)) continue;
    std::error_code rm;
    if (fs::remove_all(e.path(), rm) > 0) ++removed;
  }
  return removed;
}

void write_text_atomically(const std::filesystem::path& path, std::string_view text) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) throw std::runtime_error("write failed");
  });
}

}  // namespace doorsim
