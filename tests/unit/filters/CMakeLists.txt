# Unit tests of the pose filters. The filter tests link the filters' libraries; the plugin
# test loads the plugins from the build tree.
docksight_add_qtest(tst_filter_math SOURCES tst_filter_math.cpp LIBRARIES docksight_kalman_filter LABELS filters)
docksight_add_qtest(tst_kalman_filter SOURCES tst_kalman_filter.cpp filter_test_support.hpp
  LIBRARIES docksight_kalman_filter LABELS filters)
docksight_add_qtest(tst_ewma_filter SOURCES tst_ewma_filter.cpp filter_test_support.hpp
  LIBRARIES docksight_ewma_filter LABELS filters)
docksight_add_qtest(tst_filter_plugins SOURCES tst_filter_plugins.cpp filter_test_support.hpp LABELS filters)
add_dependencies(tst_filter_plugins docksight_filter_kalman docksight_filter_ewma)
