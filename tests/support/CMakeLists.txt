# Simulated devices on pseudo-terminals and loopback sockets, for the tests (and bench later).
add_library(finlab_fakes STATIC fake_ft300.cpp fake_servo_firmware.cpp)
target_include_directories(finlab_fakes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(finlab_fakes PUBLIC finlab_core util)
