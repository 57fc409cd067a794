target_sources(finlab_core PRIVATE
  fopdt_model.cpp pid_controller.cpp loop_analysis.cpp tuning.cpp delay_line.cpp fopdt_simulation.cpp)
