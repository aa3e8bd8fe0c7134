# Unit tests of the calibration area.
docksight_add_qtest(tst_checkerboard_calibration SOURCES tst_checkerboard_calibration.cpp
  LIBRARIES opencv_imgcodecs LABELS calibration)
