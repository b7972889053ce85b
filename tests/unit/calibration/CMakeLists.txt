# Unit tests of the calibrations (core/calibration): the fits against synthetic circles and
# ellipses, the verdict, the calibration file, and the motion calibration (its tables, the
# rotation-rate fit and the speed from a distance); and of the procedures' library
# (apps/diddy-calibrate): the recorder they hear the sensors with.
include(Catch)
add_executable(calibration_tests
  test_circle_fit.cpp
  test_ellipse_fit.cpp
  test_turn_coverage.cpp
  test_magnetometer_fit.cpp
  test_calibration_file.cpp
  test_magnetometer_calibration.cpp
  test_motion_calibration.cpp
  test_sensor_recorder.cpp)
target_link_libraries(calibration_tests PRIVATE diddy::calibration diddy_calibrate catch_main)
catch_discover_tests(calibration_tests TEST_PREFIX "calibration: ")
