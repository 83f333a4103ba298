/* Prints a line, then stores to 0x30000000, where nothing is mapped in the
 * GAP8 memory map. The simulator must stop and report the bus error with the
 * address (exit code non-zero). The second line must never appear. */
#include <gap8/runtime.h>

#include <stdint.h>

int main(void) {
    printf("about to store to unmapped address 0x30000000\n");
    *(volatile uint32_t*)0x30000000u = 0x12345678u;
    printf("ERROR: still running after the unmapped store\n");
    return 0;
}
