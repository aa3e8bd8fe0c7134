# Unit tests of the docking envelope and the manual run's summary.
docksight_add_qtest(tst_docking_envelope SOURCES tst_docking_envelope.cpp)
docksight_add_qtest(tst_manual_run_summary SOURCES tst_manual_run_summary.cpp)
docksight_add_qtest(tst_pilot_commands SOURCES tst_pilot_commands.cpp)
