#include "servo_pwm.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

/* 16 MHz / 8 = 2 MHz timer clock: one tick is 0.5 us, so OCR1A = 2 * pulse_us, and TOP = 39999
 * gives a frame of exactly 40000 ticks = 20 ms (the datasheet's f = clk / (N * (1 + TOP))). */
#define TICKS_PER_US 2u
#define FRAME_TICKS 40000u
#define FRAME_MS 20u

static sw_wave wave;              /* phase of the frame loaded into OCR1A */
static float pending_theta;       /* angle loaded into OCR1A, output from the next frame */
static uint16_t pending_pulse;
static float current_theta;       /* angle of the frame being output */
static uint16_t current_pulse;
static volatile uint32_t frames;  /* completed frames since boot */

static void load_pending(void)
{
    pending_theta = sw_theta(&wave);
    pending_pulse = sw_pulse_us(pending_theta);
    OCR1A = pending_pulse * TICKS_PER_US; /* double-buffered: takes effect at the next BOTTOM */
}

void servo_init(void)
{
    sw_stop(&wave);
    current_theta = 0.0f;
    current_pulse = SW_CENTRE_US;
    load_pending();
    PORTB &= ~_BV(PB1);
    DDRB |= _BV(PB1);
    /* TOP and the first compare value go in before the clock starts: fast PWM latches ICR1 as
     * TOP when TCCR1B is written (simavr does so only then). */
    ICR1 = FRAME_TICKS - 1;
    TCNT1 = 0;
    TCCR1A = _BV(COM1A1) | _BV(WGM11);                       /* OC1A: set at BOTTOM, clear on match */
    TIMSK1 = _BV(TOIE1);
    TCCR1B = _BV(WGM13) | _BV(WGM12) | _BV(CS11);           /* mode 14 (TOP = ICR1), clk / 8 */
}

/* At the start of each frame (the pulse already latched) compute the next frame's pulse. The sine
 * takes a couple of thousand cycles, longer than the USART's two-byte receive buffer lasts at
 * 115200 baud, so this handler lets the receive interrupt in (it cannot re-enter itself: the
 * next overflow is 20 ms away). */
ISR(TIMER1_OVF_vect, ISR_NOBLOCK)
{
    ++frames;
    current_theta = pending_theta;
    current_pulse = pending_pulse;
    sw_advance(&wave);
    load_pending();
}

/* Applies a new command to the next frame. The sine takes about 3000 cycles, longer than the
 * USART's receive buffer lasts, so it is computed with interrupts on, from a copy of the state;
 * if a frame began meanwhile (its interrupt advanced the phase) the copy is stale: compute again. */
static void apply(sw_mode mode, float x, float y, float z)
{
    for (;;) {
        uint32_t seen;
        sw_wave next;
        ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
        {
            seen = frames;
            next = wave;
        }
        switch (mode) {
        case SW_WAVE: sw_set_wave(&next, x, y, z); break;
        case SW_HOLD: sw_hold(&next, x); break;
        default: sw_stop(&next); break;
        }
        const float theta = sw_theta(&next);
        const uint16_t pulse = sw_pulse_us(theta);
        ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
        {
            /* Also stale when a frame has begun but its interrupt is still pending. */
            if (frames == seen && !(TIFR1 & _BV(TOV1))) {
                wave = next;
                pending_theta = theta;
                pending_pulse = pulse;
                OCR1A = pulse * TICKS_PER_US;
                return;
            }
        }
    }
}

void servo_stop(void) { apply(SW_STOPPED, 0.0f, 0.0f, 0.0f); }
void servo_hold(float theta_deg) { apply(SW_HOLD, theta_deg, 0.0f, 0.0f); }
void servo_set_wave(float a_deg, float b_deg, float f_hz) { apply(SW_WAVE, a_deg, b_deg, f_hz); }

servo_state servo_snapshot(void)
{
    servo_state s;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        s.wave = wave;
        s.theta_deg = current_theta;
        s.pulse_us = current_pulse;
    }
    return s;
}

uint32_t servo_uptime_ms(void)
{
    uint32_t n;
    uint16_t ticks;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        n = frames;
        ticks = TCNT1;
        /* An overflow not yet serviced: the counter has already started the next frame. */
        if ((TIFR1 & _BV(TOV1)) && ticks < FRAME_TICKS / 2)
            ++n;
    }
    return n * FRAME_MS + ticks / (TICKS_PER_US * 1000u);
}
