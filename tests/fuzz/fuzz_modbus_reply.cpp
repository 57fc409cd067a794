// The FT300 driver's decoding of its two Modbus replies (firmware registers 500..502, serial and
// year registers 510..514) on arbitrary register values. The bytes are read big-endian, as a
// Modbus reply carries them. Invariants: anything but an "F.." firmware id is refused; an accepted
// identity reads back to the registers it came from.
#include <QString>
#include <QStringList>
#include <cstdint>
#include <cstdlib>

#include "devices/ft300_sensor.h"

namespace {

void require(bool ok)
{
    if (!ok)
        std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    std::uint16_t regs[8] = {};
    for (std::size_t i = 0; i < 8 && 2 * i + 1 < size; ++i)
        regs[i] = static_cast<std::uint16_t>((data[2 * i] << 8) | data[2 * i + 1]);
    const std::uint16_t* fw = regs;
    const std::uint16_t* serial = regs + 3;

    finlab::Ft300Info info;
    info.production_year = -1;
    const bool accepted = finlab::ft300InfoFromRegisters(fw, serial, &info);
    require(accepted == ((fw[0] >> 8) == 'F'));
    if (!accepted) {
        require(info.firmware.isEmpty() && info.serial.isEmpty() && info.production_year == -1);
        return 0;
    }

    // "XYZ-major.minor.build"
    const QString& f = info.firmware;
    require(f.size() >= 9 && f[3] == QLatin1Char('-'));
    require(f[0].unicode() == (fw[0] >> 8) && f[1].unicode() == (fw[0] & 0xFF) && f[2].unicode() == (fw[1] >> 8));
    const QStringList version = f.mid(4).split(QLatin1Char('.'));
    require(version.size() == 3);
    require(version[0].toUInt() == (fw[1] & 0xFFu) && version[1].toUInt() == (fw[2] >> 8u)
            && version[2].toUInt() == (fw[2] & 0xFFu));

    const std::uint32_t number = (static_cast<std::uint32_t>(serial[3]) << 16) | serial[2];
    if (number == 0) {
        require(info.serial.isEmpty());
    } else {
        const QString& s = info.serial;
        require(s.size() >= 8 && s[3] == QLatin1Char('-'));
        require(s[0].unicode() == (serial[0] >> 8) && s[1].unicode() == (serial[0] & 0xFF)
                && s[2].unicode() == (serial[1] >> 8));
        bool ok = false;
        require(s.mid(4).toUInt(&ok) == number && ok);
    }
    require(info.production_year == serial[4]);
    return 0;
}
