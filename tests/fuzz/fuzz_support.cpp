#include "fuzz_support.h"

#include <unistd.h>

#include <fstream>
#include <system_error>

namespace doorsim::fuzz {
namespace fs = std::filesystem;

namespace {
// The folder removes itself when the program ends. (An atexit handler registered while the static
// path was being made ran after the path's destructor: valgrind saw remove_all read freed memory.)
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::string tmpl = (fs::temp_directory_path() / "doorsim-fuzz-XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) {
      std::perror("doorsim fuzz: mkdtemp");
      std::abort();
    }
    path = tmpl;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
};
}  // namespace

const fs::path& scratch_dir() {
  static const ScratchDir dir;
  return dir.path;
}

fs::path write_input(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const fs::path file = scratch_dir() / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::perror("doorsim fuzz: cannot write the input file");
    std::abort();
  }
  return file;
}

}  // namespace doorsim::fuzz
