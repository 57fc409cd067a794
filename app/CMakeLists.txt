add_library(finlab_cli STATIC
  command_line.cpp rig_options.cpp commands.cpp
  cmd_record.cpp output_claim.cpp
  cmd_probe.cpp
  experiment_cli.cpp cmd_sweep.cpp cmd_modulate.cpp cmd_step.cpp
  cmd_fit.cpp cmd_fit_step.cpp
  cmd_tune.cpp cmd_track.cpp track_session.cpp track_auto.cpp)
target_sources(finlab_cli PRIVATE cmd_plot.cpp)
target_sources(finlab_cli PRIVATE cmd_report.cpp)
target_sources(finlab_cli PRIVATE command_rig.cpp)
target_include_directories(finlab_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(finlab_cli PUBLIC finlab_core)
target_link_libraries(finlab_cli PUBLIC finlab_ui)  # finlab plot renders with the GUI's plot classes

add_executable(finlab main.cpp)
target_link_libraries(finlab PRIVATE finlab_cli finlab_ui)
set_target_properties(finlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
