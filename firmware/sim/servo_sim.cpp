#include "servo_sim.h"

#include <cstdlib>
#include <stdexcept>

extern "C" {
#include <sim_io.h>
#include <avr_ioport.h>
#include <avr_timer.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_elf.h>
}

namespace finlab::firmware {

namespace {
// One byte every 100 us: a shade slower than 115200 8N1 (86.8 us), so simavr's one-byte-at-a-time
// receiver (about 93 us per byte at the Uno's 117647 baud) never overflows its 64-byte FIFO.
constexpr uint64_t kCyclesPerByte = 1600;

void quietLogger(avr_t*, const int level, const char* format, va_list ap)
{
    if (level <= LOG_ERROR)
        vfprintf(stderr, format, ap);
}
}  // namespace

// An IO module of our own, only so that simavr tells us when it resets the core.
struct ServoSim::ResetWatch {
    avr_io_t io{};
    ServoSim* owner = nullptr;
};

ServoSim::ServoSim(const std::string& elf_path)
{
    avr_global_logger_set(quietLogger);
    elf_firmware_t fw{};
    if (elf_read_firmware(elf_path.c_str(), &fw) != 0)
        throw std::runtime_error("cannot read firmware ELF " + elf_path);
    avr_ = avr_make_mcu_by_name("atmega328p");
    if (!avr_)
        throw std::runtime_error("simavr has no atmega328p");
    avr_init(avr_);
    avr_load_firmware(avr_, &fw);
    std::free(fw.flash);  // copied into the core; the symbol table stays, the core points into it
    std::free(fw.eeprom);
    avr_->frequency = static_cast<uint32_t>(kFrequencyHz);

    // No console echo of the UART and no usleep() when the firmware reads the status register.
    uint32_t flags = 0;
    avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);

    uart_in_ = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT), onUartOut, this);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ('B'), 1), onPin, this);
    avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_TIMER_GETIRQ('1'), TIMER_IRQ_OUT_PWM0), onPwm, this);

    reset_watch_ = std::make_unique<ResetWatch>();
    reset_watch_->owner = this;
    reset_watch_->io.kind = "finlab-reset-watch";
    reset_watch_->io.reset = onReset;
    avr_register_io(avr_, &reset_watch_->io);
}

void ServoSim::onReset(avr_io_t* io)
{
    ServoSim* self = reinterpret_cast<ResetWatch*>(io)->owner;
    self->resets_.push_back(self->now());
    self->timers_lost_ = true;
    if (self->hang_) {
        self->avr_->flash[self->hang_->addr] = self->hang_->original[0];
        self->avr_->flash[self->hang_->addr + 1] = self->hang_->original[1];
        self->hang_.reset();
    }
}

bool ServoSim::hangMainLoop()
{
    if (avr_->state != cpu_Sleeping || hang_)
        return false;
    const uint32_t addr = avr_->pc;
    hang_ = Patch{addr, {avr_->flash[addr], avr_->flash[addr + 1]}};
    avr_->flash[addr] = 0xff;  // 0xcfff, little-endian: rjmp .-2
    avr_->flash[addr + 1] = 0xcf;
    return true;
}

ServoSim::~ServoSim()
{
    if (avr_)
        avr_terminate(avr_);
}

double ServoSim::now() const { return static_cast<double>(avr_->cycle) / kFrequencyHz; }


namespace {
// Does nothing: it only exists so that a sleeping core wakes at the target cycle instead of
// jumping straight on to the firmware's next timer event.
avr_cycle_count_t wakeUp(avr_t*, avr_cycle_count_t, void*) { return 0; }
}  // namespace

void ServoSim::runUntil(double t)
{
    const auto target = static_cast<avr_cycle_count_t>(t * kFrequencyHz);
    if (avr_->cycle >= target)
        return;
    avr_cycle_timer_register(avr_, target - avr_->cycle, wakeUp, this);
    while (avr_->cycle < target) {
        if (timers_lost_) {  // a core reset cancels every cycle timer, ours included
            timers_lost_ = false;
            feeding_ = false;
            scheduleFeed();
            avr_cycle_timer_register(avr_, target - avr_->cycle, wakeUp, this);
        }
        const int state = avr_run(avr_);
        if (state == cpu_Done || state == cpu_Crashed)
            throw std::runtime_error("the firmware stopped (simavr state " + std::to_string(state) + ")");
    }
}

void ServoSim::run(double seconds) { runUntil(now() + seconds); }

void ServoSim::send(const std::string& line) { sendRaw(line + "\n"); }

void ServoSim::sendRaw(const std::string& bytes)
{
    tx_ += bytes;
    scheduleFeed();
}

void ServoSim::scheduleFeed()
{
    if (feeding_ || tx_pos_ == tx_.size())
        return;
    feeding_ = true;
    avr_cycle_timer_register(avr_, kCyclesPerByte, feedNextByte, this);
}

avr_cycle_count_t ServoSim::feedNextByte(avr_t* avr, avr_cycle_count_t when, void* param)
{
    auto* self = static_cast<ServoSim*>(param);
    if (self->tx_pos_ == self->tx_.size()) {
        self->feeding_ = false;
        return 0;
    }
    avr_raise_irq(self->uart_in_, static_cast<uint8_t>(self->tx_[self->tx_pos_++]));
    self->last_byte_at_ = static_cast<double>(avr->cycle) / kFrequencyHz;
    if (self->tx_pos_ == self->tx_.size()) {
        self->feeding_ = false;
        return 0;
    }
    return when + kCyclesPerByte;
}

void ServoSim::onUartOut(avr_irq_t*, uint32_t value, void* param)
{
    auto* self = static_cast<ServoSim*>(param);
    const char c = static_cast<char>(value & 0xff);
    if (self->byte_sink_)
        self->byte_sink_(c);
    if (!self->keep_history_)
        return;
    if (c == '\n') {
        self->lines_.push_back({self->now(), self->rx_partial_});
        self->rx_partial_.clear();
    } else if (c != '\r') {
        self->rx_partial_ += c;
    }
}

void ServoSim::onPin(avr_irq_t*, uint32_t value, void* param)
{
    auto* self = static_cast<ServoSim*>(param);
    if (!self->keep_history_)
        return;
    const bool high = value != 0;
    if (!self->edges_.empty() && self->edges_.back().high == high)
        return;
    self->edges_.push_back({self->avr_->cycle, high});
}

void ServoSim::onPwm(avr_irq_t*, uint32_t value, void* param)
{
    auto* self = static_cast<ServoSim*>(param);
    if (self->keep_history_)
        self->ocr_writes_.push_back({self->avr_->cycle, value});
}

std::optional<ServoSim::Line> ServoSim::readLine(double timeout_s)
{
    const double deadline = now() + timeout_s;
    // Small steps so the line is returned close to when it arrived.
    while (lines_.empty() && now() < deadline)
        runUntil(std::min(deadline, now() + 0.001));
    if (lines_.empty())
        return std::nullopt;
    Line l = lines_.front();
    lines_.erase(lines_.begin());
    return l;
}

std::optional<ServoSim::Line> ServoSim::request(const std::string& line, double timeout_s)
{
    send(line);
    // The request takes about 100 us per byte to go out before the timeout starts.
    return readLine(timeout_s + static_cast<double>(line.size() + 1) * kCyclesPerByte / kFrequencyHz);
}

std::vector<ServoSim::Frame> ServoSim::pinPulses() const
{
    std::vector<Frame> out;
    for (std::size_t i = 0; i + 1 < edges_.size(); ++i)
        if (edges_[i].high && !edges_[i + 1].high)
            out.push_back({edges_[i].cycle / kFrequencyHz, (edges_[i + 1].cycle - edges_[i].cycle) / kFrequencyHz * 1e6});
    return out;
}

std::vector<ServoSim::Frame> ServoSim::frames() const
{
    // Each frame begins with a rising edge on D9. Its width is the OCR1A value last written
    // before that edge (OCR1A is double-buffered and loads at BOTTOM), at 0.5 us per timer tick;
    // simavr reports those writes through the timer's PWM IRQ but keeps drawing the pin edges
    // with the value the timer was started with, so before the first reported write the pin's
    // own pulse is the measurement.
    std::vector<Frame> out;
    const auto pins = pinPulses();
    std::size_t w = 0;
    bool have_write = false;
    uint32_t ocr = 0;
    for (std::size_t i = 0; i < edges_.size(); ++i) {
        if (!edges_[i].high)
            continue;
        while (w < ocr_writes_.size() && ocr_writes_[w].cycle < edges_[i].cycle) {
            ocr = ocr_writes_[w++].ocr;
            have_write = true;
        }
        const double t = edges_[i].cycle / kFrequencyHz;
        if (have_write) {
            out.push_back({t, (ocr + 1) / 2.0}); // high from BOTTOM through the match: OCR1A + 1 ticks
        } else {
            for (const Frame& p : pins)
                if (p.t == t)
                    out.push_back(p);
        }
    }
    return out;
}

}  // namespace finlab::firmware
