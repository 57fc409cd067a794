# finlab-bench: performance targets, each measured against a baseline in the same run.
add_executable(finlab-bench main.cpp bench_pipeline.cpp bench_sim.cpp)
target_link_libraries(finlab-bench PRIVATE finlab_core)
set_target_properties(finlab-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
