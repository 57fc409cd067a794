target_sources(finlab_core PRIVATE
  fopdt_plant.cpp pid_controller.cpp loop_analysis.cpp tuning.cpp delay_line.cpp fopdt_simulation.cpp
  feedforward.cpp smith_predictor.cpp thrust_estimator.cpp force_reference.cpp tracking_runner.cpp controller_spec.cpp)
target_sources(finlab_core PRIVATE tuning_responses.cpp tracking_job.cpp tracking_files.cpp)
