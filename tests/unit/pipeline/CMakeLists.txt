# Unit tests of the per-frame path.
docksight_add_qtest(tst_pipeline SOURCES tst_pipeline.cpp)
