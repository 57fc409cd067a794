#pragma once
// Runs the real servo firmware ELF in simavr (atmega328p, 16 MHz) in simulated time, talks to it
// through its USART0 IRQs and records what it commands on D9.
//
// Talking through the UART IRQs rather than uart_pty keeps everything on one thread and fully
// deterministic: the host's bytes arrive at 115200 baud of simulated time, never wall time.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct avr_t;
struct avr_irq_t;
struct avr_io_t;

namespace finlab::firmware {

class ServoSim {
public:
    static constexpr double kFrequencyHz = 16e6;

    // Loads the ELF; throws std::runtime_error when it cannot.
    explicit ServoSim(const std::string& elf_path);
    ~ServoSim();
    ServoSim(const ServoSim&) = delete;
    ServoSim& operator=(const ServoSim&) = delete;

    // Simulated seconds since power-on.
    double now() const;
    // Runs the firmware until `seconds` of simulated time have passed (from now).
    void run(double seconds);
    void runUntil(double t);

    // Queues a line ("\n" appended) to send at 115200 baud, starting now.
    void send(const std::string& line);
    // Queues raw bytes, no "\n" appended.
    void sendRaw(const std::string& bytes);
    // True when every queued byte has been handed to the UART.
    bool sendDone() const { return tx_pos_ == tx_.size(); }
    // The simulated time the last queued byte was handed over.
    double lastByteSentAt() const { return last_byte_at_; }

    struct Line {
        double t;  // when its "\n" left the firmware
        std::string text;
    };
    // The next line the firmware sends, running the firmware up to `timeout_s` more; nullopt if none.
    std::optional<Line> readLine(double timeout_s);
    // Sends a line and returns the firmware's reply (the next line it sends).
    std::optional<Line> request(const std::string& line, double timeout_s = 0.2);
    // Also hands every byte the firmware sends to `sink`, as it leaves the UART.
    void setByteSink(std::function<void(char)> sink) { byte_sink_ = std::move(sink); }
    // Whether to record lines, pin edges and OCR1A writes (on by default).
    void keepHistory(bool keep) { keep_history_ = keep; }
    // Lines received but not yet read.
    const std::vector<Line>& pendingLines() const { return lines_; }

    // One 20 ms servo frame: when it began (rising edge on D9) and its pulse width.
    struct Frame {
        double t;
        double pulse_us;
    };
    // Every frame that began so far.
    std::vector<Frame> frames() const;
    // Pulse widths measured from pin edges alone (rising to falling edge on D9).
    std::vector<Frame> pinPulses() const;

    // Fault injection: the instruction the sleeping main loop resumes at becomes a jump to itself.
    // Interrupts still run, but the main loop never again reads a line or feeds the AVR
    // watchdog. The next reset puts the instruction back. Returns false if the core was awake.
    bool hangMainLoop();
    // When the core was reset (by the AVR watchdog) since power-on.
    const std::vector<double>& resets() const { return resets_; }

private:
    static void onUartOut(avr_irq_t*, uint32_t value, void* self);
    static void onPin(avr_irq_t*, uint32_t value, void* self);
    static void onPwm(avr_irq_t*, uint32_t value, void* self);
    static uint64_t feedNextByte(avr_t*, uint64_t when, void* self);
    void scheduleFeed();
    static void onReset(avr_io_t* io);

    avr_t* avr_ = nullptr;
    avr_irq_t* uart_in_ = nullptr;

    std::string tx_;
    std::size_t tx_pos_ = 0;
    bool feeding_ = false;
    double last_byte_at_ = 0;

    bool keep_history_ = true;
    std::function<void(char)> byte_sink_;
    std::string rx_partial_;
    std::vector<Line> lines_;

    struct Edge {
        uint64_t cycle;
        bool high;
    };
    std::vector<Edge> edges_;
    struct OcrWrite {
        uint64_t cycle;
        uint32_t ocr;
    };
    std::vector<OcrWrite> ocr_writes_;

    std::vector<double> resets_;
    bool timers_lost_ = false;
    struct ResetWatch;
    std::unique_ptr<ResetWatch> reset_watch_;
    struct Patch {
        uint32_t addr;
        uint8_t original[2];
    };
    std::optional<Patch> hang_;
};

}  // namespace finlab::firmware
