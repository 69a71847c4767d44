#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "doorsim/core/fingerprint.h"
#include "doorsim/core/hash.h"

namespace fs = std::filesystem;

TEST(FileFingerprint, SameBytesSameFingerprintAnyByteChangesIt) {
  const fs::path dir = fs::temp_directory_path() / "doorsim_hash_test";
  fs::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  };
  const std::string text(3 * 1024 * 1024 + 5, 'x');  // over the read buffer, not a multiple of 8
  std::string other = text;
  other[2 * 1024 * 1024 + 3] = 'y';
  const auto a = doorsim::file_fingerprint(write("a", text));
  EXPECT_EQ(a, doorsim::file_fingerprint(write("b", text)));
  EXPECT_NE(a, doorsim::file_fingerprint(write("c", other)));
  EXPECT_NE(a, doorsim::file_fingerprint(write("d", text + "x")));
  EXPECT_NE(doorsim::file_fingerprint(write("e", "")), doorsim::file_fingerprint(write("f", std::string(1, '\0'))));
  EXPECT_EQ(doorsim::file_fingerprint(dir / "missing"), 0u);
  fs::remove_all(dir);
}

// A record's fingerprint follows a file's contents, not its path or its timestamp.
TEST(Fingerprint, FollowsContents) {
  using doorsim::Fingerprint;
  const fs::path dir = fs::temp_directory_path() / "doorsim_fingerprint_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "a.yaml") << "seed: 1\n";
  std::ofstream(dir / "b.yaml") << "seed: 1\n";
  std::ofstream(dir / "empty.yaml");
  const auto of = [](const fs::path& p) { return Fingerprint().file("config", p).hex(); };
  EXPECT_EQ(of(dir / "a.yaml"), of(dir / "b.yaml"));
  EXPECT_EQ(of(dir / "a.yaml").size(), 16u);
  EXPECT_NE(of(dir / "empty.yaml"), of(dir / "missing.yaml"));
  std::ofstream(dir / "b.yaml", std::ios::app) << "# edited\n";
  EXPECT_NE(of(dir / "a.yaml"), of(dir / "b.yaml"));
  // Labels and order count.
  EXPECT_NE(Fingerprint().text("a", "x").text("b", "y").hex(), Fingerprint().text("b", "y").text("a", "x").hex());
  EXPECT_NE(Fingerprint().text("a", "x").hex(), Fingerprint().text("b", "x").hex());
  EXPECT_NE(doorsim::program_fingerprint(), 0u);
  fs::remove_all(dir);
}
