#include "storage_text.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <memory>
#include <regex>
#include <string_view>
#include <vector>

#include "doorsim/core/input_error.h"

namespace doorsim::ensemble {
namespace {

// OpenCV allocates a matrix as its `rows`/`cols` (or `sizes`) say before it reads the data: a few
// bytes claiming 10^10 elements, or a `cols: NULL` it reads as garbage, cost gigabytes. No matrix
// has more elements than its file has characters (each takes at least one, in text or base64).
void check_matrices(const YAML::Node& node, const std::string& name, const std::string& what, std::uint64_t chars) {
  if (node.IsMap()) {
    const std::string& tag = node.Tag();
    if (tag.size() >= 13 && (tag.compare(tag.size() - 13, 13, "opencv-matrix") == 0 || tag.find("opencv-nd-matrix") != std::string::npos)) {
      std::uint64_t elements = 1;
      const auto dimension = [&](const YAML::Node& d, const char* key) {
        std::uint64_t v = 0;
        try {
          v = d.as<std::uint64_t>();
        } catch (const YAML::Exception&) {
          throw InputError(name, key, d.IsScalar() ? d.Scalar() : "", "corrupted " + what + " file: a matrix size is not a whole number");
        }
        if (v > chars) throw InputError(name, key, std::to_string(v), "corrupted " + what + " file: a matrix larger than the file");
        elements *= std::max<std::uint64_t>(v, 1);
        if (elements > chars) throw InputError(name, key, std::to_string(v), "corrupted " + what + " file: a matrix larger than the file");
      };
      for (const char* key : {"rows", "cols"})
        if (node[key]) dimension(node[key], key);
      if (node["sizes"] && node["sizes"].IsSequence())
        for (const auto& d : node["sizes"]) dimension(d, "sizes");
    }
    for (const auto& kv : node) check_matrices(kv.second, name, what, chars);
  } else if (node.IsSequence()) {
    for (const auto& item : node) check_matrices(item, name, what, chars);
  } else if (node.IsScalar() && node.Tag().size() >= 6 && node.Tag().compare(node.Tag().size() - 6, 6, "binary") == 0) {
    // OpenCV's base64 block starts with a 24-byte header naming the element types ("1f", "d",
    // "2i3f", …: counts and type letters, padded with spaces). A header naming none ("26", or
    // nothing) makes OpenCV 4.6 loop forever on the block (the fuzzer's
    // finding-opencv-base64-header-hang.yml and finding-opencv-base64-count-only-hang.yml):
    // check its grammar, every count followed by a type letter, before OpenCV reads it.
    std::string b64;
    for (const char c : node.Scalar())
      if (!std::isspace(static_cast<unsigned char>(c))) b64 += c;
    const std::vector<unsigned char> head = YAML::DecodeBase64(b64.substr(0, 32));
    std::string format(head.begin(), head.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(head.size(), 24)));
    format.erase(format.find_last_not_of(' ') + 1);  // the padding
    static const std::regex kFormat("(([1-9][0-9]*)?[ucwsifdh])+");
    const bool ok = head.size() >= 24 && std::regex_match(format, kFormat);
    if (!ok) throw InputError(name, "!!binary", b64.substr(0, 32), "corrupted " + what + " file: a binary block's header names no element type");
  }
}

// OpenCV 4.6's parser reads the root collection at the column its first line starts in and ends
// it at the first line left of that column; it then takes the next three characters for a `---`
// or `...` and, when the line after them starts with a `-` that is not `---`, loops forever
// without reading on (YAMLParser::parse). yaml-cpp reads such texts as a map and drops the rest
// (the fuzzer's finding-opencv-root-indented-hang.yml: `%YAML:1.\n   -{e:  -{e:0}\n-}\n-\n`).
// OpenCV writes one document: a `%YAML` line and a `---` line, then the root map's keys at column
// 0 with everything else indented under them. Any other line at column 0, or a first key that is
// indented, is refused: the root map then ends only at the end of the text, so OpenCV's outer
// loop never looks for a second document.
void check_one_root_map(const std::string& text, const std::string& name, const std::string& what) {
  bool header = true;
  bool key_seen = false;
  std::size_t line = 0;
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string_view row(text.data() + begin, end - begin);
    begin = end + 1;
    ++line;
    const std::size_t first = row.find_first_not_of(" \t\r");
    if (first == std::string::npos || row[first] == '#') continue;  // blank, or a comment
    if (header && (row.substr(0, 5) == "%YAML" || row.substr(0, 3) == "---")) continue;
    header = false;
    const auto c = static_cast<unsigned char>(row[0]);
    const bool key = std::isalnum(c) || c == '_';
    if (key) {
      key_seen = true;
    } else if (c != ' ' || !key_seen) {
      throw InputError(name, fmt::format("line {}", line), std::string(row.substr(0, 16)),
                       "corrupted " + what + " file: a line at column 0 (or the first one) that is not a top-level key");
    }
  }
}

}  // namespace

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
  // OpenCV writes these files as ASCII (matrices in base64). OpenCV 4.6's YAML parser loops
  // forever on some bytes above 0x7F (the fuzzer's `finding-opencv-yaml-high-bytes-hang.yml`): refuse any byte
  // that is neither printable ASCII nor a line or tab break before it sees the text.
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\n' && c != '\r' && c != '\t') || c > 0x7E) {
      throw InputError(name, fmt::format("byte {}", i), fmt::format("0x{:02X}", c),
                       "corrupted " + what + " file: not the ASCII text doorsim writes");
    }
  }
  try {
    const YAML::Node root = YAML::Load(text);
    // doorsim writes a map of keys. OpenCV 4.6's parser loops forever on some texts yaml-cpp reads
    // as one indented multi-line scalar (the fuzzer's finding-opencv-top-level-scalar-hang.yml).
    if (!root.IsMap()) throw InputError(name, "", "", "corrupted " + what + " file: not a map of keys");
    check_matrices(root, name, what, text.size());
    check_one_root_map(text, name, what);
  } catch (const YAML::Exception& e) {
    throw InputError(name, "", "", "corrupted " + what + " file: not YAML (line " + std::to_string(e.mark.line + 1) + ": " + e.msg + ")");
  }
  return text;
}

}  // namespace doorsim::ensemble
