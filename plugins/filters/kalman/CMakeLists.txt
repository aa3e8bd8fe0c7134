# The "kalman" pose filter. The filter is a static library so that tests and benchmarks link
# it; the plugin module wraps it in its factory.
add_library(docksight_kalman_filter STATIC
  adaptive_noise.cpp chi_square.cpp constant_velocity_model.cpp euler_covariance.cpp kalman_filter.cpp measurement_model.cpp so3.cpp)
docksight_embed_metadata(docksight_kalman_filter METADATA metadata.json NAMESPACE docksight::plugins::kalman)
target_include_directories(docksight_kalman_filter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(docksight_kalman_filter PUBLIC docksight::core)
set_target_properties(docksight_kalman_filter PROPERTIES POSITION_INDEPENDENT_CODE ON)
docksight_set_warnings(docksight_kalman_filter)

docksight_add_plugin(docksight_filter_kalman
  METADATA metadata.json
  SOURCES kalman_plugin.hpp
  LIBRARIES docksight_kalman_filter)
