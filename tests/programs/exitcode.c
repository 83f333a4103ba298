/* Exit-code propagation: main's return value must become the simulator's
 * (and qemu's) exit status. Expected exit code: 42. */
#include <gap8/runtime.h>

int main(void) {
    printf("returning 42 from main\n");
    return 42;
}
