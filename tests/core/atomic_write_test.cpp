#include "doorsim/core/atomic_write.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace doorsim {
namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicWrite, WritesAndReplaces) {
  const auto dir = std::filesystem::temp_directory_path() / "doorsim_atomic_test";
  std::filesystem::remove_all(dir);
  const auto file = dir / "sub" / "a.txt";
  write_text_atomically(file, "first");
  EXPECT_EQ(read_all(file), "first");
  write_text_atomically(file, "second");
  EXPECT_EQ(read_all(file), "second");
  std::filesystem::remove_all(dir);
}

TEST(AtomicWrite, FailedWriterLeavesOldFileAndNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / "doorsim_atomic_test2";
  std::filesystem::remove_all(dir);
  const auto file = dir / "b.txt";
  write_text_atomically(file, "intact");
  EXPECT_THROW(write_atomically(file,
                                [](const std::filesystem::path& tmp) {
                                  std::ofstream(tmp) << "half";
                                  throw std::runtime_error("killed");
                                }),
               std::runtime_error);
  EXPECT_EQ(read_all(file), "intact");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
  std::filesystem::remove_all(dir);
}

TEST(AtomicWrite, TemporaryKeepsExtension) {
  const auto dir = std::filesystem::temp_directory_path() / "doorsim_atomic_test3";
  std::filesystem::path seen;
  write_atomically(dir / "img.png", [&](const std::filesystem::path& tmp) {
    seen = tmp;
    std::ofstream(tmp) << "x";
  });
  EXPECT_EQ(seen.extension(), ".png");
  EXPECT_EQ(seen.parent_path(), dir);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace doorsim
