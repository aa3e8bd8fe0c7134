# Sources of the calibration area (docksight-cli calibrate), added to docksight_core.
target_sources(docksight_core PRIVATE
  calibration_frame.cpp
  led_association.cpp
  calibration_parameters.cpp
  least_squares.cpp
  calibration_fit.cpp
  residual_report.cpp
  calibration.cpp
)
