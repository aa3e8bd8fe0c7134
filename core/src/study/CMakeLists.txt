# Sources of the docking-study area (plans, trials, the error model), added to docksight_core.
target_sources(docksight_core PRIVATE
  error_model.cpp
  study_directory.cpp
  study_merge.cpp
  study_plan.cpp
  study_plots.cpp
  study_statistics.cpp
  study_trial.cpp
  trial_error_cells.cpp)
