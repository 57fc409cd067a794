#ifndef FINLAB_FIRMWARE_UART_H
#define FINLAB_FIRMWARE_UART_H
/* USART0 at 115200 8N1, interrupt-driven both ways: the main loop never polls the status register
 * (which also keeps simavr running at full speed). */
#include <stdint.h>

void uart_init(void);
/* Next received byte into *c; 0 when none is waiting. */
uint8_t uart_read(char *c);
uint8_t uart_rx_pending(void);
/* Queues a line and its "\n"; waits for room while the queue is full. */
void uart_write_line(const char *text);

#endif
