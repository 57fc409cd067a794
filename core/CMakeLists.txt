# libfinlab_core: QtCore, QtSerialPort, QtNetwork, Eigen, libmodbus. No widgets.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/finlab_version.h @ONLY)

add_library(finlab_core STATIC)
target_include_directories(finlab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(finlab_core PUBLIC Qt6::Core Qt6::Network Qt6::SerialPort Eigen3::Eigen PkgConfig::MODBUS)

add_subdirectory(signal)
add_subdirectory(rig)
add_subdirectory(io)
add_subdirectory(devices)
add_subdirectory(experiments)
add_subdirectory(identification)
add_subdirectory(control)
add_subdirectory(plot)
add_subdirectory(session)
