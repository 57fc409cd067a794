// finlab-servo-sim: the servo firmware in simavr, paced to the wall clock, on a pseudo-terminal,
// so that a serial client (FinLab's servo link, a terminal program) can talk to the real
// firmware without an Uno. Its own pty bridge rather than simavr's uart_pty: one thread, no
// /tmp/simavr-uart0 symlink shared between runs, and the bytes paced like a serial line.
#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>

#include "servo_sim.h"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) { g_stop = 1; }

int usage(const char* message)
{
    std::fprintf(stderr, "finlab-servo-sim: %s\nusage: finlab-servo-sim [--elf FILE.elf] [--link PATH]\n", message);
    return 2;
}
}  // namespace

int main(int argc, char** argv)
{
    std::string elf = FINLAB_SERVO_ELF, link;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if ((arg == "--elf" || arg == "--link") && i + 1 < argc)
            (arg == "--elf" ? elf : link) = argv[++i];
        else if (arg == "--help" || arg == "-h") {
            std::printf("usage: finlab-servo-sim [--elf FILE.elf] [--link PATH]\n"
                        "Runs the servo firmware in simavr, in real time, on a pseudo-terminal until\n"
                        "interrupted; prints the terminal's name; --link also makes PATH point to it.\n");
            return 0;
        } else
            return usage(("unknown option " + arg).c_str());
    }

    int master = -1, slave = -1;
    char name[128] = {};
    if (openpty(&master, &slave, name, nullptr, nullptr) != 0) {
        std::perror("finlab-servo-sim: openpty");
        return 1;
    }
    termios tio{};
    tcgetattr(slave, &tio);
    cfmakeraw(&tio);
    cfsetspeed(&tio, B115200);
    tcsetattr(slave, TCSANOW, &tio);
    // The slave stays open here too, so a client closing and reopening it does not hang us up.
    fcntl(master, F_SETFL, fcntl(master, F_GETFL) | O_NONBLOCK);
    if (!link.empty()) {
        unlink(link.c_str());
        if (symlink(name, link.c_str()) != 0) {
            std::fprintf(stderr, "finlab-servo-sim: cannot create the link %s: %s\n", link.c_str(), std::strerror(errno));
            return 1;
        }
    }

    try {
        finlab::firmware::ServoSim sim(elf);
        std::string out;
        sim.keepHistory(false);  // runs for hours: keep no pulse or line record
        sim.setByteSink([&out](char c) { out += c; });
        std::signal(SIGINT, onSignal);
        std::signal(SIGTERM, onSignal);
        std::printf("finlab-servo-sim: %s on %s\n", elf.c_str(), name);
        std::fflush(stdout);

        const auto start = std::chrono::steady_clock::now();
        char buf[256];
        while (!g_stop) {
            sim.run(0.001);
            const ssize_t n = read(master, buf, sizeof buf);
            if (n > 0)
                sim.sendRaw(std::string(buf, static_cast<std::size_t>(n)));
            if (!out.empty()) {
                const ssize_t w = write(master, out.data(), out.size());
                if (w > 0)
                    out.erase(0, static_cast<std::size_t>(w));
            }
            // Simulated time must not run ahead of the wall clock: the firmware's timeouts are
            // what the client would see from an Uno.
            const auto sim_at = start + std::chrono::microseconds(static_cast<long long>(sim.now() * 1e6));
            if (sim_at > std::chrono::steady_clock::now())
                std::this_thread::sleep_until(sim_at);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "finlab-servo-sim: %s\n", e.what());
        if (!link.empty())
            unlink(link.c_str());
        return 1;
    }
    if (!link.empty())
        unlink(link.c_str());
    close(slave);
    close(master);
    return 0;
}
