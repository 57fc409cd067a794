# finlab-bench: performance targets, each measured against a baseline in the same run.
add_executable(finlab-bench main.cpp bench_stream.cpp bench_pipeline.cpp bench_sim.cpp bench_plot.cpp
  bench_experiments.cpp bench_control.cpp)
target_link_libraries(finlab-bench PRIVATE finlab_core finlab_ui)
set_target_properties(finlab-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_dependencies(finlab-bench finlab)  # tracking_rmse_ratio runs the finlab track --auto chain
