#include "doorsim/core/atomic_write.h"

#include <gtest/gtest.h>

#include <unistd.h>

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

// fsync of what a rename publishes: a missing file or folder is an error, not silently skipped.
TEST(AtomicWrite, SyncOfAMissingPathThrows) {
  const auto dir = std::filesystem::temp_directory_path() / "doorsim_atomic_sync";
  std::filesystem::remove_all(dir);
  write_text_atomically(dir / "a.txt", "x");
  EXPECT_NO_THROW(sync_file(dir / "a.txt"));
  EXPECT_NO_THROW(sync_directory(dir));
  EXPECT_THROW(sync_file(dir / "missing.txt"), std::runtime_error);
  EXPECT_THROW(sync_directory(dir / "missing"), std::runtime_error);
  std::filesystem::remove_all(dir);
}

// A killed writer's temporary goes on the next run; a live process's stays.
TEST(AtomicWrite, OrphanTemporariesAreRemoved) {
  const auto dir = std::filesystem::temp_directory_path() / "doorsim_atomic_orphans";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // Process ids above the kernel's pid_max (4194304 at most) never run.
  std::ofstream(dir / ".tmp-999999999-0-report.json") << "half";
  const std::string mine = ".tmp-" + std::to_string(::getpid()) + "-0-views.csv";
  std::ofstream(dir / mine) << "being written";
  std::ofstream(dir / "report.json") << "kept";
  EXPECT_EQ(remove_orphan_temporaries(dir), 1);
  EXPECT_FALSE(std::filesystem::exists(dir / ".tmp-999999999-0-report.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / mine));
  EXPECT_TRUE(std::filesystem::exists(dir / "report.json"));
  EXPECT_EQ(remove_orphan_temporaries(dir / "missing"), 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace doorsim
