# Unit tests of the docking-study area: plans, trial error sums, the error model.
docksight_add_qtest(tst_study_plan SOURCES tst_study_plan.cpp)
docksight_add_qtest(tst_error_model SOURCES tst_error_model.cpp)
