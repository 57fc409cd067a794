# Simulated devices on pseudo-terminals and loopback sockets, for the tests (and bench later).
add_library(finlab_fakes STATIC fake_ft300.cpp fake_servo_firmware.cpp)
target_include_directories(finlab_fakes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(finlab_fakes PUBLIC finlab_core util)

add_executable(finlab-fake-ft300 fake_ft300_main.cpp)
target_link_libraries(finlab-fake-ft300 PRIVATE finlab_fakes)
set_target_properties(finlab-fake-ft300 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
