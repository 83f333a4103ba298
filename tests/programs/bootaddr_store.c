/* Prints a line, then the FC writes the BOOTADDR register of cluster core 5. Run with
 * -p cluster.cores=4: the register is mapped (the cluster control unit decodes 8) but the core does not
 * exist, and the fault must say so (not "not mapped"). The second line must never appear. */
#include <gap8/memory_map.h>
#include <gap8/regs.h>
#include <gap8/runtime.h>

#include <stdint.h>

int main(void) {
    printf("about to write BOOTADDR of cluster core 5\n");
    *(volatile uint32_t*)(GAP8_CLUSTER_CTRL_BASE + GAP8_CLUSTER_CTRL_BOOTADDR_OFFSET(5)) = 0x1C000080u;
    printf("ERROR: still running after the write to BOOTADDR 5\n");
    return 0;
}
