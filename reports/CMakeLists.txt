# Reports over scenario results: the HTML report of a run, the comparison of two runs view by
# view, and the results history (SQLite). Above scenarios/: it reads view results; nothing below
# it knows reports exist.
doorsim_module(reports
  SOURCES src/base64.cpp src/mcnemar.cpp src/run_folder.cpp src/compare.cpp src/compare_writer.cpp src/history.cpp
    src/html.cpp src/run_html.cpp src/compare_html.cpp
  DEPS doorsim::scenarios doorsim::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt opencv_imgcodecs opencv_imgproc SQLite::SQLite3 Boost::headers)
