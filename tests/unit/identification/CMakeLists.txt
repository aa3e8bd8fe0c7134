# Unit tests of the identification area.
docksight_add_qtest(tst_flash_codes SOURCES tst_flash_codes.cpp LABELS identification)
docksight_add_qtest(tst_flash_decoder SOURCES tst_flash_decoder.cpp LIBRARIES docksight_flashing_identifier
  LABELS identification)
docksight_add_qtest(tst_colour_identifier SOURCES tst_colour_identifier.cpp LIBRARIES docksight_colour_identifier
  LABELS identification)
