// Reading an earlier grid back (`train --ensemble --grid-results`): a malformed misclassified.csv
// row is an InputError naming the file, the row and the value (it used to be skipped, and the
// complementary sets were chosen from what was left).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "doorsim/core/input_error.h"
#include "doorsim/ensemble/training_run.h"

namespace doorsim::ensemble {
namespace {

namespace fs = std::filesystem;

fs::path grid_folder(const std::string& name, const std::string& misclassified_rows) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "summary.csv")
      << "type,feature,pca,classifier,f05_mean,f05_std,ppv_mean,tpr_mean,acc_mean,single_class,dims,model_bytes,"
         "reduction_bytes,seconds\n"
      << "1,COV,85,KNN-7,0.9,0.01,0.9,0.9,0.9,0,10,100,200,1.00\n";
  std::ofstream(dir / "results.csv") << "type,feature,pca,classifier,fold,part,tp,fp,tn,fn,ppv,tpr,acc,f1,f05,single_class\n"
                                     << "1,COV,85,KNN-7,0,validation,9,1,9,1,0.9,0.9,0.9,0.9,0.9,0\n";
  std::ofstream(dir / "misclassified.csv") << "type,feature,pca,classifier,image\n" << misclassified_rows;
  return dir;
}

std::string error_of(const fs::path& dir) {
  try {
    read_grid_results(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "read";
}

TEST(GridResults, MisclassifiedRowsAreReadOrRefused) {
  const auto ok = read_grid_results(grid_folder("doorsim_grid_ok", "1,COV,85,KNN-7,train/type1/a.png\n"));
  ASSERT_EQ(ok.size(), 1u);
  ASSERT_EQ(ok[0].misclassified.size(), 1u);
  EXPECT_EQ(ok[0].misclassified[0], "train/type1/a.png");
  // Too few columns, on row 3.
  std::string what = error_of(grid_folder("doorsim_grid_short", "1,COV,85,KNN-7,train/type1/a.png\n1,COV,85\n"));
  EXPECT_NE(what.find("misclassified.csv"), std::string::npos) << what;
  EXPECT_NE(what.find("row 3"), std::string::npos) << what;
  EXPECT_NE(what.find("1,COV,85"), std::string::npos) << what;
  // A configuration that summary.csv does not have.
  what = error_of(grid_folder("doorsim_grid_foreign", "2,HOG,99,RT-7,train/type2/b.png\n"));
  EXPECT_NE(what.find("row 2"), std::string::npos) << what;
  EXPECT_NE(what.find("not in summary.csv"), std::string::npos) << what;
  // No image named.
  what = error_of(grid_folder("doorsim_grid_empty", "1,COV,85,KNN-7,\n"));
  EXPECT_NE(what.find("row 2"), std::string::npos) << what;
  for (const char* d : {"doorsim_grid_ok", "doorsim_grid_short", "doorsim_grid_foreign", "doorsim_grid_empty"})
    fs::remove_all(fs::temp_directory_path() / d);
}

// The images `train --save-best` retrains on are read as the grid's are: one that does not load
// is an InputError naming the manifest and the image (--save-best used to train on an empty
// matrix in its place).
TEST(GridResults, AnImageThatDoesNotLoadIsRefused) {
  const fs::path dir = fs::temp_directory_path() / "doorsim_unreadable_image";
  fs::remove_all(dir);
  fs::create_directories(dir / "train" / "type1");
  std::ofstream(dir / "train" / "type1" / "a.png") << "not a png";
  try {
    read_images(dir, {"train/type1/a.png"});
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("manifest.csv"), std::string::npos) << what;
    EXPECT_NE(what.find("train/type1/a.png"), std::string::npos) << what;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace doorsim::ensemble
