#include "servo_wave.h"

#include <math.h>

#define TWO_PI_F 6.28318530718f
#define TURN 4294967296.0f /* 2^32 */

uint16_t sw_pulse_us(float theta_deg)
{
    const float us = (float)SW_CENTRE_US + theta_deg * (1000.0f / 90.0f);
    if (!(us > (float)SW_PULSE_MIN_US)) /* also catches NaN */
        return SW_PULSE_MIN_US;
    if (us >= (float)SW_PULSE_MAX_US)
        return SW_PULSE_MAX_US;
    return (uint16_t)(us + 0.5f);
}

void sw_stop(sw_wave *w)
{
    w->mode = SW_STOPPED;
    w->a_deg = w->b_deg = w->f_hz = w->hold_deg = 0.0f;
    w->phase = w->step = 0;
}

void sw_hold(sw_wave *w, float theta_deg)
{
    sw_stop(w);
    w->mode = SW_HOLD;
    w->hold_deg = theta_deg;
}

void sw_set_wave(sw_wave *w, float a_deg, float b_deg, float f_hz)
{
    if (w->mode != SW_WAVE) {
        sw_stop(w);
        w->mode = SW_WAVE;
    }
    w->a_deg = a_deg;
    w->b_deg = b_deg;
    w->f_hz = f_hz;
    /* f <= 20 Hz keeps the step below half a turn, inside uint32. */
    w->step = (uint32_t)(f_hz * SW_FRAME_S * TURN);
}

float sw_theta(const sw_wave *w)
{
    switch (w->mode) {
    case SW_HOLD: return w->hold_deg;
    case SW_WAVE:
        if (w->a_deg == 0.0f)
            return w->b_deg;
        return w->b_deg + w->a_deg * sinf((float)w->phase * (TWO_PI_F / TURN));
    default: return 0.0f;
    }
}

void sw_advance(sw_wave *w)
{
    if (w->mode == SW_WAVE)
        w->phase += w->step;
}
