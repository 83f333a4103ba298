/* The formatter shared by both runtimes: printf/vprintf write through putchar
 * (the runtime's backend), snprintf/vsnprintf into a buffer. Integer-only; 64-bit
 * values are converted without 64-bit division, so no compiler helper library is
 * needed (the toolchain ships none for riscv32). */
#include <gap8/runtime.h>

#include <stdint.h>

/* Where the characters go: a buffer (snprintf) or the console (buf == NULL). */
struct sink {
    char* buf;
    size_t size;  /* capacity of buf, including the terminating NUL */
    size_t count; /* characters produced so far (written or not) */
};

static void emit(struct sink* s, char c) {
    if (s->buf) {
        if (s->count + 1 < s->size) s->buf[s->count] = c;
    } else {
        putchar((unsigned char)c);
    }
    s->count++;
}

static void emit_repeat(struct sink* s, char c, int n) {
    for (int i = 0; i < n; i++)
        emit(s, c);
}

/* v /= base, returns v % base, for base <= 16, using 32-bit divisions only. */
static unsigned divmod_u64(uint64_t* v, unsigned base) {
    uint32_t hi = (uint32_t)(*v >> 32), lo = (uint32_t)*v;
    if (hi == 0) {
        *v = lo / base;
        return lo % base;
    }
    /* Long division in 16-bit digits: each partial dividend is < base << 16. */
    uint32_t q_hi = hi / base, r = hi % base;
    uint32_t x = (r << 16) | (lo >> 16);
    uint32_t q_mid = x / base;
    r = x % base;
    x = (r << 16) | (lo & 0xffff);
    uint32_t q_lo = x / base;
    r = x % base;
    *v = (uint64_t)q_hi << 32 | q_mid << 16 | q_lo;
    return r;
}

enum {
    FLAG_LEFT = 1,  /* '-' */
    FLAG_ZERO = 2,  /* '0' */
    FLAG_PLUS = 4,  /* '+' */
    FLAG_SPACE = 8, /* ' ' */
    FLAG_ALT = 16,  /* '#' */
};

struct spec {
    int flags;
    int width;     /* -1: none */
    int precision; /* -1: none */
};

static void pad_and_emit(struct sink* s, const struct spec* sp, const char* prefix, int prefix_len,
                         const char* digits, int n_digits) {
    int zeros = sp->precision > n_digits ? sp->precision - n_digits : 0;
    int len = prefix_len + zeros + n_digits;
    int pad = sp->width > len ? sp->width - len : 0;
    if (!(sp->flags & FLAG_LEFT)) {
        /* The '0' flag pads after the sign/prefix; it is ignored with a precision or '-'. */
        if ((sp->flags & FLAG_ZERO) && sp->precision < 0) {
            zeros += pad;
        } else {
            emit_repeat(s, ' ', pad);
        }
    }
    for (int i = 0; i < prefix_len; i++)
        emit(s, prefix[i]);
    emit_repeat(s, '0', zeros);
    for (int i = n_digits - 1; i >= 0; i--)
        emit(s, digits[i]); /* digits are stored reversed */
    if (sp->flags & FLAG_LEFT) emit_repeat(s, ' ', pad);
}

static void format_integer(struct sink* s, struct spec sp, uint64_t magnitude, int negative, unsigned base,
                           int upper, int is_signed, int is_pointer) {
    static const char lower_digits[] = "0123456789abcdef";
    static const char upper_digits[] = "0123456789ABCDEF";
    const char* digit_chars = upper ? upper_digits : lower_digits;
    char digits[24]; /* 2^64 in octal is 22 digits */
    int n = 0;
    int is_zero = magnitude == 0;
    while (magnitude != 0)
        digits[n++] = digit_chars[divmod_u64(&magnitude, base)];
    /* Precision 0 with value 0 prints no digits (but "%#.0o" still prints "0"). */
    if (is_zero && sp.precision != 0) digits[n++] = '0';

    char prefix[3];
    int prefix_len = 0;
    if (is_signed) {
        if (negative) {
            prefix[prefix_len++] = '-';
        } else if (sp.flags & FLAG_PLUS) {
            prefix[prefix_len++] = '+';
        } else if (sp.flags & FLAG_SPACE) {
            prefix[prefix_len++] = ' ';
        }
    }
    if (sp.flags & FLAG_ALT) {
        if (base == 8) {
            /* '#' with octal: the first digit must be 0. */
            if (n == 0 || digits[n - 1] != '0') {
                if (sp.precision <= n) sp.precision = n + 1;
            }
        } else if (base == 16 && (!is_zero || is_pointer)) {
            prefix[prefix_len++] = '0';
            prefix[prefix_len++] = upper ? 'X' : 'x';
        }
    }
    pad_and_emit(s, &sp, prefix, prefix_len, digits, n);
}

static void format_string(struct sink* s, const struct spec* sp, const char* str) {
    if (!str) str = "(null)";
    int len = 0;
    while (str[len] && (sp->precision < 0 || len < sp->precision))
        len++;
    int pad = sp->width > len ? sp->width - len : 0;
    if (!(sp->flags & FLAG_LEFT)) emit_repeat(s, ' ', pad);
    for (int i = 0; i < len; i++)
        emit(s, str[i]);
    if (sp->flags & FLAG_LEFT) emit_repeat(s, ' ', pad);
}

enum length { LEN_HH, LEN_H, LEN_INT, LEN_L, LEN_LL, LEN_Z, LEN_T, LEN_J };

static int64_t fetch_signed(va_list* ap, enum length len) {
    switch (len) {
    case LEN_HH: return (signed char)va_arg(*ap, int);
    case LEN_H: return (short)va_arg(*ap, int);
    case LEN_L: return va_arg(*ap, long);
    case LEN_LL:
    case LEN_J: return va_arg(*ap, long long);
    case LEN_Z:
    case LEN_T: return va_arg(*ap, ptrdiff_t);
    default: return va_arg(*ap, int);
    }
}

static uint64_t fetch_unsigned(va_list* ap, enum length len) {
    switch (len) {
    case LEN_HH: return (unsigned char)va_arg(*ap, unsigned);
    case LEN_H: return (unsigned short)va_arg(*ap, unsigned);
    case LEN_L: return va_arg(*ap, unsigned long);
    case LEN_LL:
    case LEN_J: return va_arg(*ap, unsigned long long);
    case LEN_Z:
    case LEN_T: return va_arg(*ap, size_t);
    default: return va_arg(*ap, unsigned);
    }
}

static int parse_number(const char** p) {
    int n = 0;
    while (**p >= '0' && **p <= '9')
        n = n * 10 + (*(*p)++ - '0');
    return n;
}

static void format(struct sink* s, const char* fmt, va_list ap_in) {
    va_list ap;
    va_copy(ap, ap_in);
    for (const char* p = fmt; *p; p++) {
        if (*p != '%') {
            emit(s, *p);
            continue;
        }
        const char* conv_start = p++;
        struct spec sp = {.flags = 0, .width = -1, .precision = -1};
        for (;; p++) {
            if (*p == '-')
                sp.flags |= FLAG_LEFT;
            else if (*p == '0')
                sp.flags |= FLAG_ZERO;
            else if (*p == '+')
                sp.flags |= FLAG_PLUS;
            else if (*p == ' ')
                sp.flags |= FLAG_SPACE;
            else if (*p == '#')
                sp.flags |= FLAG_ALT;
            else
                break;
        }
        if (*p == '*') {
            sp.width = va_arg(ap, int);
            if (sp.width < 0) { /* a negative width argument means '-' */
                sp.flags |= FLAG_LEFT;
                sp.width = -sp.width;
            }
            p++;
        } else if (*p >= '0' && *p <= '9') {
            sp.width = parse_number(&p);
        }
        if (*p == '.') {
            p++;
            if (*p == '*') {
                sp.precision = va_arg(ap, int);
                if (sp.precision < 0) sp.precision = -1; /* negative: as if omitted */
                p++;
            } else {
                sp.precision = parse_number(&p);
            }
        }
        enum length len = LEN_INT;
        if (*p == 'h') {
            len = p[1] == 'h' ? LEN_HH : LEN_H;
            p += len == LEN_HH ? 2 : 1;
        } else if (*p == 'l') {
            len = p[1] == 'l' ? LEN_LL : LEN_L;
            p += len == LEN_LL ? 2 : 1;
        } else if (*p == 'z') {
            len = LEN_Z;
            p++;
        } else if (*p == 't') {
            len = LEN_T;
            p++;
        } else if (*p == 'j') {
            len = LEN_J;
            p++;
        }
        switch (*p) {
        case 'd':
        case 'i': {
            int64_t v = fetch_signed(&ap, len);
            uint64_t magnitude = v < 0 ? -(uint64_t)v : (uint64_t)v;
            format_integer(s, sp, magnitude, v < 0, 10, 0, 1, 0);
            break;
        }
        case 'u': format_integer(s, sp, fetch_unsigned(&ap, len), 0, 10, 0, 0, 0); break;
        case 'x': format_integer(s, sp, fetch_unsigned(&ap, len), 0, 16, 0, 0, 0); break;
        case 'X': format_integer(s, sp, fetch_unsigned(&ap, len), 0, 16, 1, 0, 0); break;
        case 'o': format_integer(s, sp, fetch_unsigned(&ap, len), 0, 8, 0, 0, 0); break;
        case 'p': {
            uintptr_t v = (uintptr_t)va_arg(ap, void*);
            sp.flags |= FLAG_ALT;
            format_integer(s, sp, v, 0, 16, 0, 0, 1);
            break;
        }
        case 'c': {
            char c = (char)va_arg(ap, int);
            struct spec cs = sp;
            cs.precision = -1;
            char str[2] = {c, 0};
            if (c == 0) { /* a NUL character is printed, so no string path */
                int pad = sp.width > 1 ? sp.width - 1 : 0;
                if (!(sp.flags & FLAG_LEFT)) emit_repeat(s, ' ', pad);
                emit(s, 0);
                if (sp.flags & FLAG_LEFT) emit_repeat(s, ' ', pad);
            } else {
                format_string(s, &cs, str);
            }
            break;
        }
        case 's': format_string(s, &sp, va_arg(ap, const char*)); break;
        case '%': emit(s, '%'); break;
        default:
            /* Unknown conversion (or the string ended): print it as written. */
            for (const char* q = conv_start; q <= p && *q; q++)
                emit(s, *q);
            if (!*p) p--;
            break;
        }
    }
    va_end(ap);
}

int vprintf(const char* fmt, va_list ap) {
    struct sink s = {.buf = NULL, .size = 0, .count = 0};
    format(&s, fmt, ap);
    return (int)s.count;
}

int printf(const char* fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    int n = vprintf(fmt, ap);
    va_end(ap);
    return n;
}

int vsnprintf(char* buf, size_t size, const char* fmt, va_list ap) {
    char dummy;
    struct sink s = {.buf = size ? buf : &dummy, .size = size, .count = 0};
    format(&s, fmt, ap);
    if (size) buf[s.count < size ? s.count : size - 1] = 0;
    return (int)s.count;
}

int snprintf(char* buf, size_t size, const char* fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(buf, size, fmt, ap);
    va_end(ap);
    return n;
}

int puts(const char* str) {
    while (*str)
        putchar((unsigned char)*str++);
    putchar('\n');
    return 0;
}
