# The tail servo firmware (Arduino Uno, atmega328p @ 16 MHz), built with Debian's avr-gcc and
# avr-libc, and its simulator test host on libsimavr.
set(FW_MCU atmega328p)
set(FW_F_CPU 16000000UL)

find_program(AVR_GCC avr-gcc)
find_program(AVR_OBJCOPY avr-objcopy)
find_program(AVR_SIZE avr-size)
if(NOT AVR_GCC)
  message(FATAL_ERROR "avr-gcc not found: install the Debian package gcc-avr "
                      "(or configure with -DFINLAB_BUILD_FIRMWARE=OFF)")
endif()
if(NOT AVR_OBJCOPY)
  message(FATAL_ERROR "avr-objcopy not found: install the Debian package binutils-avr "
                      "(or configure with -DFINLAB_BUILD_FIRMWARE=OFF)")
endif()
find_path(AVR_LIBC_INCLUDE avr/io.h PATHS /usr/lib/avr/include /usr/avr/include NO_DEFAULT_PATH)
if(NOT AVR_LIBC_INCLUDE)
  message(FATAL_ERROR "avr-libc headers (avr/io.h) not found: install the Debian package avr-libc "
                      "(or configure with -DFINLAB_BUILD_FIRMWARE=OFF)")
endif()
find_path(SIMAVR_INCLUDE_DIR sim_avr.h PATH_SUFFIXES simavr)
find_library(SIMAVR_LIBRARY simavr)
if(NOT SIMAVR_INCLUDE_DIR OR NOT SIMAVR_LIBRARY)
  message(FATAL_ERROR "simavr headers or library not found: install the Debian packages simavr and "
                      "libsimavr-dev (or configure with -DFINLAB_BUILD_FIRMWARE=OFF)")
endif()
find_library(ELF_LIBRARY elf)
if(NOT ELF_LIBRARY)
  message(FATAL_ERROR "libelf not found (simavr reads the firmware ELF with it): install the Debian "
                      "package libelf-dev (or configure with -DFINLAB_BUILD_FIRMWARE=OFF)")
endif()

set(FW_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src)
set(FW_SOURCES ${FW_DIR}/main.c ${FW_DIR}/uart.c ${FW_DIR}/servo_pwm.c ${FW_DIR}/servo_wave.c
               ${FW_DIR}/line_protocol.c)
set(FW_HEADERS ${FW_DIR}/uart.h ${FW_DIR}/servo_pwm.h ${FW_DIR}/servo_wave.h ${FW_DIR}/line_protocol.h)
set(FW_ELF ${CMAKE_CURRENT_BINARY_DIR}/finlab-servo.elf)
set(FW_HEX ${CMAKE_CURRENT_BINARY_DIR}/finlab-servo.hex)

add_custom_command(
  OUTPUT ${FW_ELF}
  COMMAND ${AVR_GCC} -mmcu=${FW_MCU} -DF_CPU=${FW_F_CPU} -DFINLAB_FIRMWARE_VERSION="${PROJECT_VERSION}"
          -Os -g -std=gnu11 -Wall -Wextra -Werror -ffunction-sections -fdata-sections
          -Wl,--gc-sections -o ${FW_ELF} ${FW_SOURCES} -lm
  DEPENDS ${FW_SOURCES} ${FW_HEADERS}
  COMMENT "Building the servo firmware (avr-gcc, ${FW_MCU})"
  VERBATIM)
add_custom_command(
  OUTPUT ${FW_HEX}
  COMMAND ${AVR_OBJCOPY} -O ihex -R .eeprom ${FW_ELF} ${FW_HEX}
  DEPENDS ${FW_ELF}
  COMMENT "Writing finlab-servo.hex"
  VERBATIM)
add_custom_target(finlab_servo_firmware ALL DEPENDS ${FW_ELF} ${FW_HEX})
set(FINLAB_SERVO_ELF ${FW_ELF} CACHE INTERNAL "The servo firmware ELF, for simulator tests")

# The simulator host: runs the ELF in simavr and talks to it over its UART.
add_library(finlab_servo_sim STATIC sim/servo_sim.cpp sim/servo_sim.h)
target_include_directories(finlab_servo_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/sim
                                            PRIVATE ${SIMAVR_INCLUDE_DIR})
target_link_libraries(finlab_servo_sim PUBLIC ${SIMAVR_LIBRARY} ${ELF_LIBRARY} pthread)
add_dependencies(finlab_servo_sim finlab_servo_firmware)

# The firmware in real time on a pseudo-terminal, for serial clients without an Uno.
add_executable(finlab-servo-sim sim/servo_sim_main.cpp)
target_link_libraries(finlab-servo-sim PRIVATE finlab_servo_sim util)
target_compile_definitions(finlab-servo-sim PRIVATE FINLAB_SERVO_ELF="${FW_ELF}")
set_target_properties(finlab-servo-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

if(FINLAB_BUILD_TESTS)
  # The protocol and waveform code compiled for the host.
  finlab_add_test(tst_line_protocol SOURCES tests/tst_line_protocol.cpp src/line_protocol.c src/servo_wave.c)
  target_include_directories(tst_line_protocol PRIVATE ${FW_DIR})
  # The real firmware in simavr.
  finlab_add_test(tst_firmware_sim SOURCES tests/tst_firmware_sim.cpp LIBS finlab_servo_sim)
  target_compile_definitions(tst_firmware_sim PRIVATE FINLAB_SERVO_ELF="${FW_ELF}")
  add_dependencies(tst_firmware_sim finlab_servo_firmware)
  # finlab-servo-sim as a serial client sees it.
  finlab_add_test(tst_servo_sim_pty SOURCES tests/tst_servo_sim_pty.cpp LIBS Qt6::SerialPort)
  target_compile_definitions(tst_servo_sim_pty PRIVATE FINLAB_SERVO_SIM="$<TARGET_FILE:finlab-servo-sim>")
  add_dependencies(tst_servo_sim_pty finlab-servo-sim)
endif()
