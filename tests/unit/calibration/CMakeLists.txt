# Unit tests of the calibration fit (docksight-cli calibrate's core).
docksight_add_qtest(tst_calibration SOURCES tst_calibration.cpp ../pose/pose_test_support.hpp LABELS calibration)
