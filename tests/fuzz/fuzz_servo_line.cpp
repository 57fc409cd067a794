// The servo firmware's line protocol (firmware/src/line_protocol.c, compiled for the host) on
// arbitrary bytes: split into lines by the firmware's own reader, each line parsed. Invariants:
// whatever is accepted lies inside the rig's limits; a refusal has an error reply; no line handed
// out is longer than LP_MAX_LINE; the status line of an accepted state fits its buffer.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "line_protocol.h"

namespace {

void require(bool ok)
{
    if (!ok)
        std::abort();
}

void checkCommand(const lp_command& c, lp_status* state)
{
    switch (c.kind) {
    case LP_CMD_WAVE:
        require(std::isfinite(c.a_deg) && std::isfinite(c.b_deg) && std::isfinite(c.f_hz));
        require(std::fabs(c.b_deg) <= LP_B_MAX_DEG + LP_TOLERANCE);
        require(c.a_deg >= 0.0f && c.a_deg + std::fabs(c.b_deg) <= LP_AMPLITUDE_SUM_MAX_DEG + 2 * LP_TOLERANCE);
        require(c.f_hz >= 0.0f && c.f_hz <= LP_F_MAX_HZ + LP_TOLERANCE);
        require(c.a_deg * c.f_hz <= LP_SPEED_LIMIT_DEG_HZ + LP_TOLERANCE);
        require(c.a_deg == 0.0f || c.f_hz > 0.0f);
        // The angle it will drive, b + a sin(.), is inside the servo's range.
        require(std::fabs(c.b_deg) + c.a_deg <= LP_THETA_MAX_DEG + 2 * LP_TOLERANCE);
        state->a_deg = c.a_deg;
        state->b_deg = c.b_deg;
        state->f_hz = c.f_hz;
        state->theta_deg = c.b_deg;
        break;
    case LP_CMD_HOLD:
        require(std::isfinite(c.theta_deg) && std::fabs(c.theta_deg) <= LP_THETA_MAX_DEG + LP_TOLERANCE);
        state->a_deg = 0.0f;
        state->f_hz = 0.0f;
        state->theta_deg = c.theta_deg;
        break;
    case LP_CMD_TIMEOUT:
        require(c.timeout_ms >= LP_TIMEOUT_MIN_MS && c.timeout_ms <= LP_TIMEOUT_MAX_MS);
        state->wd_ms = c.timeout_ms;
        break;
    case LP_CMD_STOP:
    case LP_CMD_STATUS:
    case LP_CMD_VERSION:
        break;
    default:
        require(false);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    lp_reader reader;
    lp_reader_init(&reader);
    lp_status state{};
    state.wd_ms = LP_TIMEOUT_DEFAULT_MS;
    state.pulse_us = 1500;
    for (std::size_t i = 0; i < size; ++i) {
        const lp_reader_event e = lp_reader_feed(&reader, static_cast<char>(data[i]));
        if (e == LP_READER_TOO_LONG) {
            require(lp_error_reply(LP_ERR_LINE_TOO_LONG) != nullptr);
            continue;
        }
        if (e != LP_READER_LINE)
            continue;
        require(reader.len <= LP_MAX_LINE && reader.buf[reader.len] == '\0');
        lp_command cmd;
        std::memset(&cmd, 0xA5, sizeof cmd);
        const lp_result r = lp_parse_line(reader.buf, reader.len, &cmd);
        if (r == LP_OK)
            checkCommand(cmd, &state);
        else if (r != LP_EMPTY)
            require(lp_error_reply(r) != nullptr);
        char status[96];
        require(lp_format_status(status, sizeof status, &state) > 0);
    }
    // The parser alone, on the whole input as one line (it must refuse what is too long).
    lp_command cmd;
    const lp_result r = lp_parse_line(reinterpret_cast<const char*>(data), size, &cmd);
    if (size > LP_MAX_LINE)
        require(r == LP_ERR_LINE_TOO_LONG);
    if (r == LP_OK)
        checkCommand(cmd, &state);
    return 0;
}
