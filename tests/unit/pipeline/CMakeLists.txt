# Unit tests of the per-frame path.
docksight_add_qtest(tst_pipeline SOURCES tst_pipeline.cpp)
docksight_add_qtest(tst_pixel_noise_scale SOURCES tst_pixel_noise_scale.cpp)
