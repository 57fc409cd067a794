#include "line_protocol.h"

#include <stdio.h>
#include <string.h>

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

typedef struct {
    const char *p, *end;
} cursor;

static void skip_spaces(cursor *c)
{
    while (c->p < c->end && is_space(*c->p))
        ++c->p;
}

static int at_end(cursor *c)
{
    skip_spaces(c);
    return c->p == c->end;
}

/* Strict decimal: [+-]digits[.digits] or [+-].digits, nothing else. Hand-written rather than
 * strtod because strtod's grammar differs between avr-libc and glibc (hex floats, inf, nan,
 * locale), and the protocol needs one grammar on both sides of the link. Returns 0 on bad input. */
static int parse_number(cursor *c, float *out)
{
    skip_spaces(c);
    const char *p = c->p;
    int negative = 0;
    if (p < c->end && (*p == '+' || *p == '-')) {
        negative = *p == '-';
        ++p;
    }
    float value = 0.0f;
    int digits = 0;
    while (p < c->end && *p >= '0' && *p <= '9') {
        /* Anything past 1e6 is out of every range anyway; stop growing so it stays finite. */
        if (value < 1e6f)
            value = value * 10.0f + (float)(*p - '0');
        ++p;
        ++digits;
    }
    if (p < c->end && *p == '.') {
        ++p;
        float scale = 0.1f;
        while (p < c->end && *p >= '0' && *p <= '9') {
            value += scale * (float)(*p - '0');
            scale *= 0.1f;
            ++p;
            ++digits;
        }
    }
    if (digits == 0 || (p < c->end && !is_space(*p)))
        return 0;
    c->p = p;
    *out = negative ? -value : value;
    return 1;
}

static float absf(float v) { return v < 0.0f ? -v : v; }

static lp_result check_wave(float a, float b, float f)
{
    if (absf(b) > LP_B_MAX_DEG + LP_TOLERANCE)
        return LP_ERR_OUT_OF_RANGE;
    if (a < 0.0f || a > LP_AMPLITUDE_SUM_MAX_DEG - absf(b) + LP_TOLERANCE)
        return LP_ERR_OUT_OF_RANGE;
    if (f < 0.0f || f > LP_F_MAX_HZ + LP_TOLERANCE)
        return LP_ERR_OUT_OF_RANGE;
    if (a > 0.0f && f <= 0.0f)
        return LP_ERR_OUT_OF_RANGE;
    if (a * f > LP_SPEED_LIMIT_DEG_HZ + LP_TOLERANCE)
        return LP_ERR_OUT_OF_RANGE;
    return LP_OK;
}

lp_result lp_parse_line(const char *line, size_t len, lp_command *out)
{
    if (len > LP_MAX_LINE)
        return LP_ERR_LINE_TOO_LONG;
    cursor c = {line, line + len};
    if (at_end(&c))
        return LP_EMPTY;
    const char letter = *c.p++;
    if (c.p < c.end && !is_space(*c.p))
        return LP_ERR_UNKNOWN_COMMAND; /* "Wx", "STOP", ... */

    lp_command cmd;
    memset(&cmd, 0, sizeof cmd);
    float v[3];
    int wanted;
    switch (letter) {
    case 'W': cmd.kind = LP_CMD_WAVE; wanted = 3; break;
    case 'P': cmd.kind = LP_CMD_HOLD; wanted = 1; break;
    case 'S': cmd.kind = LP_CMD_STOP; wanted = 0; break;
    case 'T': cmd.kind = LP_CMD_TIMEOUT; wanted = 1; break;
    case '?': cmd.kind = LP_CMD_STATUS; wanted = 0; break;
    case 'V': cmd.kind = LP_CMD_VERSION; wanted = 0; break;
    default: return LP_ERR_UNKNOWN_COMMAND;
    }
    for (int i = 0; i < wanted; ++i)
        if (!parse_number(&c, &v[i]))
            return LP_ERR_BAD_NUMBER;
    if (!at_end(&c))
        return LP_ERR_BAD_NUMBER; /* an extra argument */

    switch (cmd.kind) {
    case LP_CMD_WAVE: {
        const lp_result r = check_wave(v[0], v[1], v[2]);
        if (r != LP_OK)
            return r;
        cmd.a_deg = v[0];
        cmd.b_deg = v[1];
        cmd.f_hz = v[0] > 0.0f ? v[2] : 0.0f;
        break;
    }
    case LP_CMD_HOLD:
        if (absf(v[0]) > LP_THETA_MAX_DEG + LP_TOLERANCE)
            return LP_ERR_OUT_OF_RANGE;
        cmd.theta_deg = v[0];
        break;
    case LP_CMD_TIMEOUT: {
        const float ms = v[0];
        if ((float)(long)ms != ms)
            return LP_ERR_BAD_NUMBER; /* milliseconds are whole */
        if (ms < LP_TIMEOUT_MIN_MS || ms > LP_TIMEOUT_MAX_MS)
            return LP_ERR_OUT_OF_RANGE;
        cmd.timeout_ms = (uint16_t)ms;
        break;
    }
    default:
        break;
    }
    *out = cmd;
    return LP_OK;
}

const char *lp_error_reply(lp_result r)
{
    switch (r) {
    case LP_ERR_UNKNOWN_COMMAND: return "ERR unknown command";
    case LP_ERR_BAD_NUMBER: return "ERR bad number";
    case LP_ERR_OUT_OF_RANGE: return "ERR out of range";
    case LP_ERR_LINE_TOO_LONG: return "ERR line too long";
    default: return NULL;
    }
}

void lp_reader_init(lp_reader *r)
{
    r->len = 0;
    r->overflow = 0;
    r->delivered = 0;
    r->buf[0] = '\0';
}

lp_reader_event lp_reader_feed(lp_reader *r, char c)
{
    if (r->delivered) {
        r->delivered = 0;
        r->len = 0;
    }
    if (c == '\n') {
        if (r->overflow) {
            r->overflow = 0;
            r->len = 0;
            return LP_READER_TOO_LONG;
        }
        r->buf[r->len] = '\0';
        r->delivered = 1;
        return LP_READER_LINE;
    }
    if (c == '\r' || r->overflow)
        return LP_READER_MORE;
    if (r->len >= LP_MAX_LINE) {
        r->overflow = 1;
        r->len = 0;
        return LP_READER_MORE;
    }
    r->buf[r->len++] = c;
    return LP_READER_MORE;
}

/* Appends v with `decimals` (0..3) decimals, rounded half away from zero. */
static int append_fixed(char *buf, size_t size, size_t *pos, float v, int decimals)
{
    static const long scales[] = {1, 10, 100, 1000};
    const long scale = scales[decimals];
    const int negative = v < 0.0f;
    const float mag = negative ? -v : v;
    const long scaled = (long)(mag * (float)scale + 0.5f);
    int n;
    if (decimals == 0)
        n = snprintf(buf + *pos, size - *pos, "%s%ld", negative && scaled ? "-" : "", scaled);
    else
        n = snprintf(buf + *pos, size - *pos, decimals == 1 ? "%s%ld.%01ld" : decimals == 2 ? "%s%ld.%02ld" : "%s%ld.%03ld",
                     negative && scaled ? "-" : "", scaled / scale, scaled % scale);
    if (n < 0 || (size_t)n >= size - *pos)
        return 0;
    *pos += (size_t)n;
    return 1;
}

static int append_text(char *buf, size_t size, size_t *pos, const char *text)
{
    const size_t n = strlen(text);
    if (n >= size - *pos)
        return 0;
    memcpy(buf + *pos, text, n + 1);
    *pos += n;
    return 1;
}

size_t lp_format_status(char *buf, size_t size, const lp_status *s)
{
    size_t pos = 0;
    char tail[64];
    if (size == 0)
        return 0;
    buf[0] = '\0';
    const int ok = append_text(buf, size, &pos, "STATUS a=") && append_fixed(buf, size, &pos, s->a_deg, 2)
        && append_text(buf, size, &pos, " b=") && append_fixed(buf, size, &pos, s->b_deg, 2)
        && append_text(buf, size, &pos, " f=") && append_fixed(buf, size, &pos, s->f_hz, 3)
        && append_text(buf, size, &pos, " theta=") && append_fixed(buf, size, &pos, s->theta_deg, 2);
    if (!ok)
        return 0;
    snprintf(tail, sizeof tail, " pulse_us=%u wd_ms=%u uptime_ms=%lu", (unsigned)s->pulse_us, (unsigned)s->wd_ms,
             (unsigned long)s->uptime_ms);
    if (!append_text(buf, size, &pos, tail))
        return 0;
    return pos;
}
