/*
 * FinLab tail servo firmware for an Arduino Uno (atmega328p, 16 MHz): reads protocol lines from
 * USART0, drives the servo pulse on D9 and centres the tail when the host falls silent.
 */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/sleep.h>
#include <avr/wdt.h>

#include "line_protocol.h"
#include "servo_pwm.h"
#include "uart.h"

#ifndef FINLAB_FIRMWARE_VERSION
#define FINLAB_FIRMWARE_VERSION "0.0.0"
#endif

/* After a watchdog reset the watchdog stays enabled with its shortest period: turn it off before
 * the C runtime's start-up could outlast it. */
void early_wdt_off(void) __attribute__((naked, used, section(".init3")));
void early_wdt_off(void)
{
    MCUSR = 0;
    wdt_disable();
}

static uint16_t link_timeout_ms = LP_TIMEOUT_DEFAULT_MS;
static uint32_t last_valid_ms;
static uint8_t link_armed; /* a valid line has arrived since boot or the last WATCHDOG */

static void reply_status(void)
{
    const servo_state s = servo_snapshot();
    lp_status st;
    st.a_deg = s.wave.mode == SW_WAVE ? s.wave.a_deg : 0.0f;
    st.b_deg = s.wave.mode == SW_WAVE ? s.wave.b_deg : 0.0f;
    st.f_hz = s.wave.mode == SW_WAVE ? s.wave.f_hz : 0.0f;
    st.theta_deg = s.theta_deg;
    st.pulse_us = s.pulse_us;
    st.wd_ms = link_timeout_ms;
    st.uptime_ms = servo_uptime_ms();
    char line[96];
    if (lp_format_status(line, sizeof line, &st))
        uart_write_line(line);
    else
        uart_write_line("ERR status too long");
}

static void execute(const lp_command *cmd)
{
    switch (cmd->kind) {
    case LP_CMD_WAVE: servo_set_wave(cmd->a_deg, cmd->b_deg, cmd->f_hz); break;
    case LP_CMD_HOLD: servo_hold(cmd->theta_deg); break;
    case LP_CMD_STOP: servo_stop(); break;
    case LP_CMD_TIMEOUT: link_timeout_ms = cmd->timeout_ms; break;
    case LP_CMD_STATUS: reply_status(); return;
    case LP_CMD_VERSION: uart_write_line("VERSION finlab-servo " FINLAB_FIRMWARE_VERSION " atmega328p"); return;
    }
    uart_write_line("OK");
}

static void handle_line(const lp_reader *reader)
{
    lp_command cmd;
    const lp_result r = lp_parse_line(reader->buf, reader->len, &cmd);
    if (r == LP_EMPTY)
        return;
    if (r != LP_OK) {
        uart_write_line(lp_error_reply(r));
        return;
    }
    last_valid_ms = servo_uptime_ms();
    link_armed = 1;
    execute(&cmd);
}

static void check_link(void)
{
    if (!link_armed || servo_uptime_ms() - last_valid_ms < link_timeout_ms)
        return;
    link_armed = 0; /* one WATCHDOG per silence */
    servo_stop();
    uart_write_line("WATCHDOG");
}

int main(void)
{
    servo_init();
    uart_init();
    /* A main loop that stops running (the overflow interrupt wakes it every 20 ms) resets the
     * chip, which boots centred. */
    wdt_enable(WDTO_250MS);
    set_sleep_mode(SLEEP_MODE_IDLE);
    sei();

    lp_reader reader;
    lp_reader_init(&reader);
    for (;;) {
        wdt_reset();
        char c;
        while (uart_read(&c)) {
            const lp_reader_event e = lp_reader_feed(&reader, c);
            if (e == LP_READER_LINE)
                handle_line(&reader);
            else if (e == LP_READER_TOO_LONG)
                uart_write_line(lp_error_reply(LP_ERR_LINE_TOO_LONG));
        }
        check_link();
        /* Sleep until the next interrupt; the check and the sleep are atomic (sei takes effect
         * after the following instruction), so a byte arriving in between still wakes us. */
        cli();
        if (!uart_rx_pending()) {
            sleep_enable();
            sei();
            sleep_cpu();
            sleep_disable();
        }
        sei();
    }
}
