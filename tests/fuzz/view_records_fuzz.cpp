// Shard and view records (OUT/shard-I-of-N.jsonl, OUT/.views/NNNNNNN.json), from other machines or
// an interrupted run. Two real paths: `doorsim merge` (scenarios::merge_shards on the bytes as a
// shard file: bad input must be an InputError) and a run's resume (each line parsed as a view
// record, as run_suite does; it redoes a view whose record throws, so any std::exception is fine
// there, but a crash, hang or UB is not).
#include <nlohmann/json.hpp>

#include <sstream>

#include "doorsim/scenarios/suite_runner.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const fs::path dir = doorsim::fuzz::scratch_dir() / "shards";
  fs::create_directories(dir);
  const auto file = doorsim::fuzz::write_input(data, size, "shards/shard-0-of-1.jsonl");
  doorsim::scenarios::SuiteSpec suite;  // the seeds' headers carry this suite_hash
  suite.file = "fuzz.yaml";
  suite.hash = "00000000000f0022";
  doorsim::fuzz::expect_only_input_errors([&] {
    std::string filter, model;
    // No program version and no model hash expected: the seeds' headers carry neither (shards from
    // before fingerprints), so the fuzzer gets past those checks to the rest of the header.
    const doorsim::scenarios::ShardExpectation expect;
    (void)doorsim::scenarios::merge_shards(suite, {dir}, doorsim::fuzz::scratch_dir() / "merged", expect, &filter, &model);
  });
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  std::string line;
  while (std::getline(lines, line)) {
    try {
      (void)doorsim::scenarios::ViewResult::from_json(nlohmann::json::parse(line));
    } catch (const std::exception&) {
      // a damaged record: the resumed run does that view again
    }
  }
  return 0;
}
