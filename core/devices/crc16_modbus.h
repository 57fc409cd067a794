#pragma once
// CRC-16/MODBUS (init 0xFFFF, reflected polynomial 0xA001), low byte first on the wire.
// Hand-written because libmodbus keeps its CRC routine private; the FT300's stream frames use the
// same CRC and are parsed outside libmodbus.
#include <cstddef>
#include <cstdint>

namespace finlab {

std::uint16_t crc16Modbus(const std::uint8_t* data, std::size_t size);

}  // namespace finlab
