/* Prints a line, then stores to the boot ROM, which is mapped but read-only. The simulator must stop
 * with a store access fault that says so (not "not mapped"). The second line must never appear. */
#include <gap8/memory_map.h>
#include <gap8/runtime.h>

#include <stdint.h>

int main(void) {
    printf("about to store to the boot ROM\n");
    *(volatile uint32_t*)(GAP8_ROM_BASE + 0x10) = 0x12345678u;
    printf("ERROR: still running after the store to ROM\n");
    return 0;
}
