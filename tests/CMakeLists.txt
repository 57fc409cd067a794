# Qt Test suites, run by CTest under the offscreen platform. Tests link the libraries, not the app;
# command-line tests run the real `finlab` binary.
function(finlab_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_SOURCES)
    set(T_SOURCES ${name}.cpp)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE finlab_core Qt6::Test ${T_LIBS})
  target_compile_definitions(${name} PRIVATE FINLAB_BIN="$<TARGET_FILE:finlab>"
                                             FINLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT}
                       ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8")
endfunction()

finlab_add_test(tst_signal)
finlab_add_test(tst_rig_core)
finlab_add_test(tst_sim_targets)
finlab_add_test(tst_csv)
finlab_add_test(tst_record_cli)
add_dependencies(tst_record_cli finlab)

if(FINLAB_BUILD_BENCH)
  finlab_add_test(tst_bench_smoke)
  target_compile_definitions(tst_bench_smoke PRIVATE FINLAB_BENCH_BIN="$<TARGET_FILE:finlab-bench>")
  add_dependencies(tst_bench_smoke finlab-bench)
endif()

add_subdirectory(fuzz)
# Device drivers against simulated devices on pseudo-terminals (tests/support: finlab_fakes).
add_subdirectory(support)
finlab_add_test(tst_ft300_parser TIMEOUT 60)
finlab_add_test(tst_ft300_driver TIMEOUT 120 LIBS finlab_fakes)
finlab_add_test(tst_servo_link TIMEOUT 60 LIBS finlab_fakes)
finlab_add_test(tst_ur5_tow TIMEOUT 60)
finlab_add_test(tst_hardware_rig TIMEOUT 120 LIBS finlab_fakes)
finlab_add_test(tst_hardware_cli TIMEOUT 120 LIBS finlab_fakes)
add_dependencies(tst_hardware_cli finlab)
finlab_add_test(tst_experiments)
finlab_add_test(tst_sweep_cli)
add_dependencies(tst_sweep_cli finlab)
finlab_add_test(tst_identification)
finlab_add_test(tst_fit_cli)
add_dependencies(tst_fit_cli finlab)
# GUI (issue 7): plot data logic, the window driven as an operator would, translations, finlab plot.
finlab_add_test(tst_plot_core)
finlab_add_test(tst_rig_session TIMEOUT 120)
finlab_add_test(tst_gui LIBS finlab_ui)
finlab_add_test(tst_gui_latency LIBS finlab_ui)
finlab_add_test(tst_gui_limits LIBS finlab_ui)
finlab_add_test(tst_translations LIBS finlab_ui)
target_compile_definitions(tst_translations PRIVATE LUPDATE_BIN="$<TARGET_FILE:Qt6::lupdate>")
finlab_add_test(tst_plot_cli LIBS Qt6::Svg Qt6::Gui)
add_dependencies(tst_plot_cli finlab)
finlab_add_test(tst_control)
finlab_add_test(tst_control_cli)
add_dependencies(tst_control_cli finlab)

# Reliability: limits never crossed, whatever the command path; a sweep under FT300 byte
# corruption (docs/RELIABILITY.md).
finlab_add_test(tst_reliability_limits TIMEOUT 120)
finlab_add_test(tst_reliability_faults TIMEOUT 120)
# Sessions browser, fin comparison, PDF reports and `finlab report` (issue 8).
finlab_add_test(tst_session_info)
finlab_add_test(tst_gui_sessions TIMEOUT 120 LIBS finlab_ui)
add_dependencies(tst_gui_sessions finlab)
# Not a test: takes docs/screenshots/sessions.png and fins.png under Xvfb (docs/GUI.md).
add_executable(sessions_shots shots/sessions_shots.cpp)
target_link_libraries(sessions_shots PRIVATE finlab_ui)
