// Crash safety: `doorsim run` and `doorsim dataset` killed with SIGKILL at several points (once
// N view records exist), started again each time, and finished: every output file is byte for
// byte the one an uninterrupted run writes (the killed runs on one thread, the uninterrupted one
// on two). Nothing doorsim writes holds a timestamp or a duration, so every file is compared:
// the reports, the view records, the shard file, the manifest and every image.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "file_bytes.h"
#include "synthetic_ensemble.h"

namespace {

namespace fs = std::filesystem;

// Starts doorsim with `args` (stdout and stderr to a log file); returns its process id.
pid_t start(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::string exe = DOORSIM_EXE;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    FILE* f = std::fopen(log.c_str(), "a");
    if (f) {
      dup2(fileno(f), 1);
      dup2(fileno(f), 2);
    }
    execv(DOORSIM_EXE, argv.data());
    _exit(127);
  }
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// View records in a folder (finished, published ones: not temporaries).
int records(const fs::path& dir, const std::string& ext) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ext && e.path().filename().string().rfind(".tmp-", 0) != 0) ++n;
  return n;
}

// Runs doorsim and kills it with SIGKILL once `dir` holds at least `at` records; returns how
// many records there were when it died (or -1 when it finished first).
int run_and_kill(const std::vector<std::string>& args, const fs::path& dir, const std::string& ext, int at,
                 const fs::path& log) {
  const pid_t pid = start(args, log);
  for (;;) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return -1;
    if (records(dir, ext) >= at) {
      kill(pid, SIGKILL);
      wait_for(pid);
      return records(dir, ext);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

// Every file under `root`, relative path → bytes (temporaries a killed writer left included:
// there must be none where the uninterrupted run has none).
std::map<std::string, std::string> tree(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out[fs::relative(e.path(), root).string()] = doorsim::testing::file_bytes(e.path());
  return out;
}

void expect_same_tree(const fs::path& a, const fs::path& b) {
  const auto ta = tree(a), tb = tree(b);
  for (const auto& [name, bytes] : ta) {
    const auto it = tb.find(name);
    if (it == tb.end()) {
      ADD_FAILURE() << name << " only in " << a;
    } else {
      EXPECT_TRUE(bytes == it->second) << name << " differs";
    }
  }
  for (const auto& [name, bytes] : tb)
    if (!ta.count(name)) ADD_FAILURE() << name << " only in " << b;
}

const char* kSuite = R"(suite: kill
seed: 9
sensor: xtion
defaults:
  approach: {sweep: {distance_m: [0.8, 1.4, 4], yaw_deg: [-20, 20, 2]}}
gates: {max_fp_rate: 0.5}
scenarios:
  - scenes: [oak_lever_matte, wall_switches_sign, office_knob_chrome]
)";

TEST(KillResume, RunKilledThreeTimesGivesTheUninterruptedOutputs) {
  const fs::path dir = fs::temp_directory_path() / "doorsim_kill_run";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "kill.yaml") << kSuite;
  doorsim::testing::synthetic_ensemble().save(dir / "model.yml.gz");
  const auto args = [&](const fs::path& out, int jobs) {
    return std::vector<std::string>{"run", (dir / "kill.yaml").string(), "--model", (dir / "model.yml.gz").string(),
                                    "--no-triage", "--jobs", std::to_string(jobs), "--out", out.string()};
  };
  const int reference = wait_for(start(args(dir / "reference", 2), dir / "reference.log"));
  ASSERT_TRUE(reference == 0 || reference == 1) << "see " << (dir / "reference.log");
  const int total = records(dir / "reference" / ".views", ".json");
  ASSERT_EQ(total, 24);
  int killed = 0;
  for (int at : {1, 9, 17}) {
    const int left = run_and_kill(args(dir / "killed", 1), dir / "killed" / ".views", ".json", at, dir / "killed.log");
    std::printf("run: SIGKILL once %d records existed: %d of %d records when it died\n", at, left, total);
    if (left >= 0 && left < total) ++killed;
  }
  EXPECT_GE(killed, 2) << "the runs finished before they could be killed";
  EXPECT_EQ(wait_for(start(args(dir / "killed", 2), dir / "killed.log")), reference);
  expect_same_tree(dir / "reference", dir / "killed");
  if (!HasFailure()) fs::remove_all(dir);
}

TEST(KillResume, DatasetKilledThreeTimesGivesTheUninterruptedOutputs) {
  const fs::path dir = fs::temp_directory_path() / "doorsim_kill_dataset";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "ds.yaml") << "seed: 4\nvariants_per_scene: 2\nviews_per_variant: {train: 4, test: 2}\n"
                                    "splits: {train: [oak_panel], test: [hotel_room]}\n"
                                    "scenes: [oak_lever_matte, hotel_knob_brushed]\n";
  const auto args = [&](const fs::path& out, int jobs) {
    return std::vector<std::string>{"dataset", "--config", (dir / "ds.yaml").string(), "--jobs", std::to_string(jobs),
                                    "--out", out.string()};
  };
  ASSERT_EQ(wait_for(start(args(dir / "reference", 2), dir / "reference.log")), 0) << "see " << (dir / "reference.log");
  const int total = records(dir / "reference" / ".views", ".csv");
  ASSERT_EQ(total, 12);
  int killed = 0;
  for (int at : {1, 5, 9}) {
    const int left = run_and_kill(args(dir / "killed", 1), dir / "killed" / ".views", ".csv", at, dir / "killed.log");
    std::printf("dataset: SIGKILL once %d records existed: %d of %d records when it died\n", at, left, total);
    if (left >= 0 && left < total) ++killed;
  }
  EXPECT_GE(killed, 2) << "the runs finished before they could be killed";
  ASSERT_EQ(wait_for(start(args(dir / "killed", 2), dir / "killed.log")), 0);
  expect_same_tree(dir / "reference", dir / "killed");
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
