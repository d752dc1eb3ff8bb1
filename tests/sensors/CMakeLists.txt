# One test program per source file (tests/sensors/<name>_test.cpp -> test_sensors_<name>); OpenCV
# with calib3d, so tests compare against cv::projectPoints.
file(GLOB sensor_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${sensor_tests})
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "_test$" "" stem ${stem})
  s2sim_test(test_sensors_${stem}
    SOURCES ${source} ${CMAKE_CURRENT_SOURCE_DIR}/../scenarios/lsan_suppressions.cpp
    LIBS s2sim_sensors s2sim_scenarios s2sim_maps ${OpenCV_LIBS} ZLIB::ZLIB)
endforeach()
