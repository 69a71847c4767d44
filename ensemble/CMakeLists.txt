doorsim_module(ensemble
  SOURCES src/features.cpp src/metrics.cpp src/pca_reduction.cpp src/leading_components.cpp src/symmetric_eigen.cpp src/classifier.cpp src/svm_search.cpp src/cross_validation.cpp src/training_run.cpp src/model_file.cpp src/studentized_range.cpp src/tukey_hsd.cpp src/stacking.cpp src/selection.cpp src/ensemble_protocol.cpp src/stacked_ensemble.cpp src/reject_margins.cpp src/one_handle_vetoes.cpp src/storage_text.cpp
  DEPS doorsim::core opencv_core opencv_ml
  PRIVATE_DEPS doorsim_lapack ZLIB::ZLIB yaml-cpp opencv_imgproc opencv_objdetect opencv_imgcodecs fmt::fmt TBB::tbb spdlog::spdlog)
