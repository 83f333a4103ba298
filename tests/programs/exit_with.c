/* Exits with EXIT_CODE (a -D of the build): the process status rule of gap8sim exec
 * (sim/cli/exit_codes.h) for codes the status cannot carry as they are. */
#include <gap8/runtime.h>

int main(void) {
    printf("exiting with %d\n", EXIT_CODE);
    return EXIT_CODE;
}
