#include "uart.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/wdt.h>
#include <util/atomic.h>

#define RX_SIZE 64 /* powers of two: the indices wrap with a mask */
#define TX_SIZE 128

static volatile char rx_buf[RX_SIZE];
static volatile uint8_t rx_head, rx_tail;
static volatile char tx_buf[TX_SIZE];
static volatile uint8_t tx_head, tx_tail;

void uart_init(void)
{
    /* 16 MHz / (8 * (16 + 1)) = 117647 baud, 2.1 % from 115200: what every Uno uses. */
    UCSR0A = _BV(U2X0);
    UBRR0H = 0;
    UBRR0L = 16;
    UCSR0C = _BV(UCSZ01) | _BV(UCSZ00); /* 8N1 */
    UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
}

ISR(USART_RX_vect)
{
    const char c = UDR0;
    const uint8_t next = (rx_head + 1) & (RX_SIZE - 1);
    if (next != rx_tail) { /* a full queue drops the byte; the line then fails to parse */
        rx_buf[rx_head] = c;
        rx_head = next;
    }
}

ISR(USART_UDRE_vect)
{
    if (tx_tail == tx_head) {
        UCSR0B &= ~_BV(UDRIE0);
        return;
    }
    UDR0 = tx_buf[tx_tail];
    tx_tail = (tx_tail + 1) & (TX_SIZE - 1);
}

uint8_t uart_rx_pending(void) { return rx_head != rx_tail; }

uint8_t uart_read(char *c)
{
    if (rx_head == rx_tail)
        return 0;
    *c = rx_buf[rx_tail];
    rx_tail = (rx_tail + 1) & (RX_SIZE - 1);
    return 1;
}

static void put(char c)
{
    const uint8_t next = (tx_head + 1) & (TX_SIZE - 1);
    while (next == tx_tail)
        wdt_reset(); /* the UDRE interrupt is draining the queue */
    tx_buf[tx_head] = c;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        tx_head = next;
        UCSR0B |= _BV(UDRIE0);
    }
}

void uart_write_line(const char *text)
{
    while (*text)
        put(*text++);
    put('\n');
}
