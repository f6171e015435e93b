/* Memory of the QEMU MPS2 boards mps2-an386 (Cortex-M4F) and mps2-an500 (Cortex-M7): code in
   ZBT SSRAM1 at 0x00000000 (the vector table is read from there at reset), data, heap-free
   .bss and the stack in ZBT SSRAM2/3 at 0x20000000. Both boards have 4 MiB at each; the image
   uses far less (doc/firmware.md). */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  DATA (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

STACK_SIZE = 0x4000;  /* 16 KiB; doc/firmware.md gives the measured depth of plan() */

ENTRY(Reset_Handler)

SECTIONS
{
  .text :
  {
    KEEP(*(.vectors))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    . = ALIGN(4);
  } > CODE

  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > CODE

  __data_load = LOADADDR(.data);
  .data :
  {
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > DATA AT > CODE

  .bss (NOLOAD) :
  {
    __bss_start = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > DATA

  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    __stack_limit = .;
    . = . + STACK_SIZE;
    __stack_top = .;
  } > DATA

  /DISCARD/ : { *(.ARM.attributes) }
}
