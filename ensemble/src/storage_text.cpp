#include "storage_text.h"

#include <yaml-cpp/yaml.h>
#include <zlib.h>

#include <memory>

#include "doorsim/core/input_error.h"

namespace doorsim::ensemble {

std::string read_storage_text(const std::filesystem::path& file, const std::string& what) {
  const std::string name = file.string();
  // gzread reads plain files as they are and gzip files decompressed.
  const std::unique_ptr<gzFile_s, int (*)(gzFile)> in(gzopen(name.c_str(), "rb"), gzclose);
  if (!in) throw InputError(name, "", "", "cannot open the " + what + " file");
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const int n = gzread(in.get(), buffer, sizeof buffer);
    if (n < 0) throw InputError(name, "", "", "corrupted or truncated " + what + " file (bad gzip data)");
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  int error = Z_OK;
  gzerror(in.get(), &error);
  if (error != Z_OK && error != Z_BUF_ERROR) throw InputError(name, "", "", "corrupted or truncated " + what + " file");
  try {
    (void)YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name, "", "", "corrupted " + what + " file: not YAML (line " + std::to_string(e.mark.line + 1) + ": " + e.msg + ")");
  }
  return text;
}

}  // namespace doorsim::ensemble
