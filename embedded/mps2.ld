/* Linker script of the QEMU test images (embedded/, make qemu-test): the MPS2 boards of QEMU
 * mps2-an386 (Cortex-M4F) and mps2-an500 (Cortex-M7) both map 4 MiB of SSRAM1 at 0x00000000
 * (code, the vector table first) and 4 MiB of SSRAM2/3 at 0x20000000 (data, heap, stack). */
ENTRY(reset_handler)

MEMORY
{
    CODE (rx) : ORIGIN = 0x00000000, LENGTH = 4M
    RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* the stack: the top 256 KiB of RAM (the runtime needs about 10 KiB) */
__stack_size = 256K;

SECTIONS
{
    .text :
    {
        KEEP(*(.vectors))
        *(.text .text.*)
        *(.rodata .rodata.*)
        KEEP(*(.init))
        KEEP(*(.fini))
        . = ALIGN(4);
        __preinit_array_start = .;
        KEEP(*(.preinit_array))
        __preinit_array_end = .;
        __init_array_start = .;
        KEEP(*(SORT(.init_array.*)))
        KEEP(*(.init_array))
        __init_array_end = .;
        __fini_array_start = .;
        KEEP(*(SORT(.fini_array.*)))
        KEEP(*(.fini_array))
        __fini_array_end = .;
    } > CODE

    .ARM.exidx :
    {
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    } > CODE

    . = ALIGN(8);
    __data_load = .;
    .data : AT(__data_load)
    {
        __data_start = .;
        *(.data .data.*)
        . = ALIGN(8);
        __data_end = .;
    } > RAM

    .bss (NOLOAD) :
    {
        __bss_start__ = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(8);
        __bss_end__ = .;
    } > RAM

    end = .;
    __end__ = .;
    __stack_limit = ORIGIN(RAM) + LENGTH(RAM) - __stack_size;
    __stack_top = ORIGIN(RAM) + LENGTH(RAM);
    __heap_limit = __stack_limit;
}
