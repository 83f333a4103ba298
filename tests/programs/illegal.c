/* Prints a line, then executes an all-zero instruction word (defined illegal
 * in RISC-V). No trap handler is installed: the simulator must stop and report
 * the illegal instruction with its PC (exit code non-zero). The second line
 * must never appear. */
#include <gap8/runtime.h>

int main(void) {
    printf("about to execute an illegal instruction\n");
    __asm__ volatile(".word 0x00000000");
    printf("ERROR: still running after the illegal instruction\n");
    return 0;
}
