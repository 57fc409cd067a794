#pragma once
// Polls `condition` every 5 ms until it holds (true) or `timeout_ms` passes (false): for what a
// fake device or a reader thread does on its own time.
#include <chrono>
#include <functional>
#include <thread>

namespace finlab::testing {

inline bool eventually(const std::function<bool()>& condition, int timeout_ms = 5000)
{
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (!condition()) {
        if (std::chrono::steady_clock::now() > end)
            return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
}

}  // namespace finlab::testing
