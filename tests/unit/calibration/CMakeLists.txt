# Unit tests of the calibration area.
docksight_add_qtest(tst_checkerboard_calibration SOURCES tst_checkerboard_calibration.cpp
  LIBRARIES opencv_imgcodecs LABELS calibration)
# The calibration fit (docksight-cli calibrate's core).
docksight_add_qtest(tst_calibration SOURCES tst_calibration.cpp ../pose/pose_test_support.hpp LABELS calibration)
