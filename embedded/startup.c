/**
 * @file startup.c
 * @brief Reset and vector table of the QEMU test images (mps2-an386 Cortex-M4F, mps2-an500
 * Cortex-M7; linker script mps2.ld): enable the FPU, copy .data, clear .bss, open the
 * semihosting handles of newlib's librdimon, run main, exit through semihosting.
 *
 * Also the instruction counter of the images: QEMU runs them with -icount (every instruction
 * advances the virtual clock by 2^shift ns), and the CMSDK APB timer 0 of both boards counts
 * down at its 25 MHz clock from that virtual clock, so its ticks are instructions times a
 * constant that the driver calibrates on a loop of known length (qemu_driver.c).
 */
#include <stdint.h>
#include <stdlib.h>

extern uint32_t __data_load, __data_start, __data_end, __bss_start__, __bss_end__;
extern uint32_t __stack_top;
extern int main(void);
extern void initialise_monitor_handles(void);
extern void __libc_init_array(void);

void reset_handler(void);
void fault_handler(void);

#define CPACR (*(volatile uint32_t *)0xE000ED88u)

void reset_handler(void)
{
    uint32_t *src = &__data_load;
    uint32_t *dst = &__data_start;
    CPACR |= 0xFu << 20; /* CP10, CP11: full access to the FPU */
    __asm volatile("dsb\n\tisb" ::: "memory");
    while (dst < &__data_end) {
        *dst++ = *src++;
    }
    for (dst = &__bss_start__; dst < &__bss_end__; ++dst) {
        *dst = 0u;
    }
    initialise_monitor_handles();
    __libc_init_array();
    exit(main());
}

void fault_handler(void)
{
    /* a fault (bad memory access, undefined instruction): leave through semihosting */
    _Exit(99);
}

/* the initial stack pointer, reset, then every exception to the fault handler */
__attribute__((section(".vectors"), used)) static void (*const vectors[16])(void) = {
    (void (*)(void))(uintptr_t)&__stack_top, reset_handler, fault_handler, fault_handler,
    fault_handler, fault_handler, fault_handler, 0, 0, 0, 0, fault_handler, fault_handler, 0,
    fault_handler, fault_handler,
};

/* newlib stubs librdimon does not give */
void _init(void);
void _fini(void);
void _init(void) {}
void _fini(void) {}
