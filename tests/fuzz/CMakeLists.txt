# libFuzzer targets (fuzz_*). With -DFINLAB_FUZZ=ON (clang) they are real fuzzers; in every other
# build the same entry points are linked with replay_main.cpp and run over their seed corpora as
# regression tests, so an input that once crashed stays fixed.
function(finlab_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT F_SOURCES)
    set(F_SOURCES ${name}.cpp)
  endif()
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(FINLAB_FUZZ)
    add_executable(${name} ${F_SOURCES})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${name} ${F_SOURCES} replay_main.cpp)
    add_test(NAME ${name}_corpus COMMAND ${name} ${corpus})
    set_tests_properties(${name}_corpus PROPERTIES TIMEOUT 120 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
  target_link_libraries(${name} PRIVATE finlab_core ${F_LIBS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endfunction()

finlab_add_fuzzer(fuzz_csv_reader)
finlab_add_fuzzer(fuzz_ft300_stream)
finlab_add_fuzzer(fuzz_modbus_reply)
finlab_add_fuzzer(fuzz_plan_json)
finlab_add_fuzzer(fuzz_model_json SOURCES fuzz_model_json.cpp fuzz_model_json_control.cpp)
# The firmware's line protocol, compiled for the host.
finlab_add_fuzzer(fuzz_servo_line SOURCES fuzz_servo_line.cpp ${PROJECT_SOURCE_DIR}/firmware/src/line_protocol.c)
target_include_directories(fuzz_servo_line PRIVATE ${PROJECT_SOURCE_DIR}/firmware/src)
