/* The FC's peripherals as a program sees them: GPIO direction and output
 * registers read back what was written, and the FC timer counts up while
 * enabled and holds while stopped. */
#include <gap8/gpio.h>
#include <gap8/runtime.h>
#include <gap8/timer.h>

#include <stdint.h>

static int failures;

static void check(const char* what, int ok) {
    printf("%-40s %s\n", what, ok ? "ok" : "WRONG");
    if (!ok) failures++;
}

int main(void) {
    gap8_gpio_set_dir(3, 1);
    gap8_gpio_set_dir(5, 1);
    check("GPIO PADDIR reads back pins 3 and 5", gap8_gpio_dir_mask() == (1u << 3 | 1u << 5));
    gap8_gpio_write(3, 1);
    check("GPIO PADOUT pin 3 high", gap8_gpio_out_mask() == 1u << 3);
    gap8_gpio_write(5, 1);
    gap8_gpio_write(3, 0);
    check("GPIO PADOUT pin 5 high, pin 3 low", gap8_gpio_out_mask() == 1u << 5);
    gap8_gpio_set_dir(3, 0);
    check("GPIO PADDIR pin 3 back to input", gap8_gpio_dir_mask() == 1u << 5);

    gap8_timer_start();
    uint32_t t0 = gap8_timer_read();
    volatile uint32_t spin = 0;
    for (int i = 0; i < 200; i++)
        spin += (uint32_t)i;
    uint32_t t1 = gap8_timer_read();
    check("FC timer advances over a 200-iteration loop", t1 - t0 >= 200);
    gap8_timer_stop();
    uint32_t t2 = gap8_timer_read();
    for (int i = 0; i < 200; i++)
        spin += (uint32_t)i;
    check("FC timer holds while stopped", gap8_timer_read() == t2);
    gap8_timer_start();
    check("FC timer restarts from 0", gap8_timer_read() < t1);
    (void)spin;

    printf("%d failures\n", failures);
    return failures;
}
