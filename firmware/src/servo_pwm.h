#ifndef FINLAB_FIRMWARE_SERVO_PWM_H
#define FINLAB_FIRMWARE_SERVO_PWM_H
/* The servo pulse on D9 (PB1, OC1A): Timer1 fast PWM, a 20 ms frame, the pulse width of each
 * frame computed by the overflow interrupt of the frame before. */
#include <stdint.h>

#include "servo_wave.h"

void servo_init(void); /* centred from the first frame */
/* Changes take effect from the next frame. */
void servo_stop(void);
void servo_hold(float theta_deg);
void servo_set_wave(float a_deg, float b_deg, float f_hz);

typedef struct {
    sw_wave wave;        /* the command */
    float theta_deg;     /* the angle of the frame being output now */
    uint16_t pulse_us;   /* and its pulse */
} servo_state;
servo_state servo_snapshot(void);

/* Milliseconds since boot, counted from the frames and the timer itself. */
uint32_t servo_uptime_ms(void);

#endif
