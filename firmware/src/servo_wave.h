#ifndef FINLAB_FIRMWARE_SERVO_WAVE_H
#define FINLAB_FIRMWARE_SERVO_WAVE_H
/*
 * The tail command frame by frame, free of AVR dependencies (host unit tests use it too).
 * theta = b + a*sin(2*pi*phase), the phase advancing by f * 20 ms per servo frame. The phase is a
 * 32-bit fraction of a turn: it wraps exactly, never loses precision over a long run, and a new
 * (a, b, f) keeps it, so waveform changes are phase-continuous.
 */
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SW_FRAME_S 0.02f /* 50 Hz servo frame */
#define SW_CENTRE_US 1500
#define SW_PULSE_MIN_US 500
#define SW_PULSE_MAX_US 2500

typedef enum { SW_STOPPED, SW_HOLD, SW_WAVE } sw_mode;

typedef struct {
    sw_mode mode;
    float a_deg, b_deg, f_hz; /* SW_WAVE */
    float hold_deg;           /* SW_HOLD */
    uint32_t phase;           /* phase of the frame `theta_deg` belongs to, 2^32 = one turn */
    uint32_t step;            /* phase advance per frame */
} sw_wave;

/* pulse_us = 1500 + theta * 1000 / 90, rounded, clamped to 500..2500. */
uint16_t sw_pulse_us(float theta_deg);

void sw_stop(sw_wave *w);
void sw_hold(sw_wave *w, float theta_deg);
/* Starts at phase 0 when not already flapping; otherwise keeps the phase. */
void sw_set_wave(sw_wave *w, float a_deg, float b_deg, float f_hz);
/* The angle at the current phase. */
float sw_theta(const sw_wave *w);
/* Moves on by one frame. */
void sw_advance(sw_wave *w);

#ifdef __cplusplus
}
#endif

#endif
