# Device drivers of the hardware rig: FT300 (libmodbus + stream parser), servo link, UR5 tow.
target_sources(finlab_core PRIVATE
  crc16_modbus.cpp ft300_frame_parser.cpp stream_clock.cpp serial_port.cpp ft300_sensor.cpp
  servo_link.cpp ur5_tow.cpp hardware_rig.cpp)
