/* Declares tohost at an address where nothing is mapped (0x30000000, an absolute symbol). The loader
 * must refuse the program before it runs, naming the file, the symbol's address and the memories. */
#include <gap8/runtime.h>

__asm__(".globl tohost\n.set tohost, 0x30000000");

int main(void) {
    puts("not reached: the loader accepted tohost outside RAM");
    return 0;
}
