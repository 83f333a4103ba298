/* Prints a line and never ends: the simulator's --max-cycles limit must stop it
 * (exit code non-zero). */
#include <gap8/runtime.h>

#include <stdint.h>

int main(void) {
    printf("spinning forever\n");
    volatile uint32_t counter = 0;
    for (;;)
        counter++;
}
