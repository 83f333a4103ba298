/* Deep and branching recursion: naive Fibonacci, Ackermann, the towers of
 * Hanoi and a recursive-descent expression evaluator. Exercises jal/jalr,
 * the stack in FC TCDM and callee-saved registers. */
#include <gap8/runtime.h>

#include <stdint.h>

static uint32_t calls;

__attribute__((noinline)) static uint32_t fib(uint32_t n) {
    calls++;
    return n < 2 ? n : fib(n - 1) + fib(n - 2);
}

static uint32_t fib_iter(uint32_t n) {
    uint32_t a = 0, b = 1;
    for (uint32_t i = 0; i < n; i++) {
        uint32_t t = a + b;
        a = b;
        b = t;
    }
    return a;
}

__attribute__((noinline)) static uint32_t ackermann(uint32_t m, uint32_t n) {
    calls++;
    if (m == 0) return n + 1;
    if (n == 0) return ackermann(m - 1, 1);
    return ackermann(m - 1, ackermann(m, n - 1));
}

/* Moves n discs from peg `from` to peg `to`; folds every move into a checksum. */
__attribute__((noinline)) static uint32_t hanoi(int n, int from, int to, int via, uint32_t* checksum) {
    if (n == 0) return 0;
    uint32_t moves = hanoi(n - 1, from, via, to, checksum);
    *checksum = *checksum * 31 + (uint32_t)(from * 3 + to);
    return moves + 1 + hanoi(n - 1, via, to, from, checksum);
}

/* expr := term (('+'|'-') term)*; term := factor (('*'|'/'|'%') factor)*;
 * factor := number | '-' factor | '(' expr ')' */
static const char* cursor;
static int32_t parse_expr(void);

static int32_t parse_factor(void) {
    if (*cursor == '-') {
        cursor++;
        return -parse_factor();
    }
    if (*cursor == '(') {
        cursor++;
        int32_t v = parse_expr();
        cursor++; /* ')' */
        return v;
    }
    int32_t v = 0;
    while (*cursor >= '0' && *cursor <= '9')
        v = v * 10 + (*cursor++ - '0');
    return v;
}

static int32_t parse_term(void) {
    int32_t v = parse_factor();
    while (*cursor == '*' || *cursor == '/' || *cursor == '%') {
        char op = *cursor++;
        int32_t rhs = parse_factor();
        v = op == '*' ? v * rhs : op == '/' ? v / rhs : v % rhs;
    }
    return v;
}

static int32_t parse_expr(void) {
    int32_t v = parse_term();
    while (*cursor == '+' || *cursor == '-') {
        char op = *cursor++;
        int32_t rhs = parse_term();
        v = op == '+' ? v + rhs : v - rhs;
    }
    return v;
}

static int32_t evaluate(const char* text) {
    cursor = text;
    return parse_expr();
}

int main(void) {
    for (uint32_t n = 0; n <= 24; n += 4) {
        calls = 0;
        uint32_t f = fib(n);
        printf("fib(%u) = %u (iterative %u, %u calls)\n", n, f, fib_iter(n), calls);
    }
    printf("fib_iter(47) = %u\n", fib_iter(47));

    for (uint32_t m = 0; m <= 3; m++) {
        for (uint32_t n = 0; n <= 4; n++) {
            calls = 0;
            uint32_t a = ackermann(m, n);
            printf("ackermann(%u, %u) = %u (%u calls)\n", m, n, a, calls);
        }
    }

    for (int n = 1; n <= 16; n += 5) {
        uint32_t checksum = 0;
        uint32_t moves = hanoi(n, 0, 2, 1, &checksum);
        printf("hanoi(%d) = %u moves, checksum 0x%08x\n", n, moves, checksum);
    }

    static const char* const exprs[] = {
        "1+2*3", "(1+2)*3", "100/7", "100%7", "-(3-10)*((2+3)*(4-1))", "2*(3+(4*(5+(6*(7+8)))))",
        "-7/2",  "-7%2",
    };
    for (unsigned i = 0; i < sizeof exprs / sizeof exprs[0]; i++)
        printf("%s = %d\n", exprs[i], evaluate(exprs[i]));
    return 0;
}
