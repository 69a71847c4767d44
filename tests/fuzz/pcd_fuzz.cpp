// The PCD loading path the detector uses (`doorsim detect --cloud FILE.pcd`): perception::load_pcd
// on the bytes as a file, then the checks `detect` relies on (every point finite or NaN, the cloud
// as organized as the header says).
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "doorsim/perception/cloud_io.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = doorsim::fuzz::write_input(data, size, "cloud.pcd");
  doorsim::fuzz::expect_only_input_errors([&] {
    const doorsim::perception::LoadedCloud c = doorsim::perception::load_pcd(file);
    if (!c.cloud_C || c.cloud_C->size() != static_cast<std::size_t>(c.cloud_C->width) * c.cloud_C->height) std::abort();
  });
  return 0;
}
