#ifndef FINLAB_FIRMWARE_LINE_PROTOCOL_H
#define FINLAB_FIRMWARE_LINE_PROTOCOL_H
/*
 * The servo's ASCII line protocol, free of any AVR dependency so that the same code runs in the
 * firmware, in host unit tests and under a fuzzer.
 *
 * A line is a command letter and its numbers separated by spaces or tabs, ended by '\n'; '\r' is
 * ignored anywhere. Commands:
 *   W a b f   waveform theta = b + a*sin(2*pi*f*t), degrees and Hz
 *   P theta   hold an angle
 *   S         stop and centre
 *   T ms      watchdog timeout, 100..10000 ms
 *   ?         one status line
 *   V         one version line
 * Every value is range-checked here, so the firmware never acts on a command the rig forbids.
 */
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Longest accepted line, without its '\n'. The longest useful command ("W -12.345 47.655 1.7605")
 * is about half of this. */
#define LP_MAX_LINE 48

/* Rig limits, the same defaults as the host's RigLimits. */
#define LP_B_MAX_DEG 20.0f
#define LP_AMPLITUDE_SUM_MAX_DEG 60.0f /* a + |b| */
#define LP_SPEED_LIMIT_DEG_HZ 84.0f    /* a * f */
#define LP_F_MAX_HZ 20.0f
#define LP_THETA_MAX_DEG 60.0f
/* Decimal input such as 60 * 1.4 lands a hair above 84 in binary floating point. */
#define LP_TOLERANCE 1e-3f
#define LP_TIMEOUT_MIN_MS 100
#define LP_TIMEOUT_MAX_MS 10000
#define LP_TIMEOUT_DEFAULT_MS 1000

typedef enum {
    LP_OK = 0,
    LP_EMPTY,               /* blank line: ignored, no reply */
    LP_ERR_UNKNOWN_COMMAND,
    LP_ERR_BAD_NUMBER,      /* not a number, or a missing or extra argument */
    LP_ERR_OUT_OF_RANGE,
    LP_ERR_LINE_TOO_LONG
} lp_result;

typedef enum {
    LP_CMD_WAVE,
    LP_CMD_HOLD,
    LP_CMD_STOP,
    LP_CMD_TIMEOUT,
    LP_CMD_STATUS,
    LP_CMD_VERSION
} lp_command_kind;

typedef struct {
    lp_command_kind kind;
    float a_deg, b_deg, f_hz; /* LP_CMD_WAVE */
    float theta_deg;          /* LP_CMD_HOLD */
    uint16_t timeout_ms;      /* LP_CMD_TIMEOUT */
} lp_command;

/* Parses one line (without '\n'; '\r' ignored) of `len` bytes, which need not be NUL-terminated.
 * Fills *out only on LP_OK. */
lp_result lp_parse_line(const char *line, size_t len, lp_command *out);

/* The reply line for an error, without "\n": "ERR unknown command", ... NULL for LP_OK/LP_EMPTY. */
const char *lp_error_reply(lp_result r);

/* Collects bytes into lines. A line longer than LP_MAX_LINE is discarded up to its '\n' and
 * reported once as LP_READER_TOO_LONG. */
typedef struct {
    char buf[LP_MAX_LINE + 1];
    uint8_t len;
    uint8_t overflow;  /* the current line has exceeded LP_MAX_LINE */
    uint8_t delivered; /* buf holds a line already handed out */
} lp_reader;

typedef enum { LP_READER_MORE, LP_READER_LINE, LP_READER_TOO_LONG } lp_reader_event;

void lp_reader_init(lp_reader *r);
/* On LP_READER_LINE the line is r->buf[0..r->len) (also NUL-terminated) until the next feed. */
lp_reader_event lp_reader_feed(lp_reader *r, char c);

/* What `?` reports. */
typedef struct {
    float a_deg, b_deg, f_hz, theta_deg;
    uint16_t pulse_us;
    uint16_t wd_ms;
    uint32_t uptime_ms;
} lp_status;

/* "STATUS a=30.00 b=0.00 f=1.000 theta=-12.34 pulse_us=1363 wd_ms=1000 uptime_ms=5234"
 * into buf (NUL-terminated, no "\n"); returns the length, or 0 if it does not fit. */
size_t lp_format_status(char *buf, size_t size, const lp_status *s);

#ifdef __cplusplus
}
#endif

#endif
