# libfinlab_ui: Qt Widgets + Qt Charts on top of core. No device or math code here.
add_library(finlab_ui STATIC main_window.cpp)
target_include_directories(finlab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(finlab_ui PUBLIC finlab_core Qt6::Widgets Qt6::Charts Qt6::Svg)
