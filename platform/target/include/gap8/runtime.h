/* The target runtime's C API: console output, formatted printing, exit and the
 * few string functions the compiler may call on its own. Both runtimes (gap8:
 * the simulated fabric controller; qemu: Linux user mode, for differential
 * testing) implement it, so a program written against it runs on either. */
#ifndef GAP8_RUNTIME_H
#define GAP8_RUNTIME_H

#include <stdarg.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/// Writes one character to the console; returns it (as unsigned char).
int putchar(int c);
/// Writes s and a newline; returns a non-negative value.
int puts(const char* s);

/// printf subset: %d %i %u %x %X %o %c %s %p %%, flags - 0 + space #,
/// width and precision (numbers or *), lengths hh h l ll z t j. No floats.
int printf(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
int vprintf(const char* fmt, va_list ap) __attribute__((format(printf, 1, 0)));
/// Like printf into buf (always NUL-terminated if size > 0); returns the length the
/// full output would have had.
int snprintf(char* buf, size_t size, const char* fmt, ...) __attribute__((format(printf, 3, 4)));
int vsnprintf(char* buf, size_t size, const char* fmt, va_list ap) __attribute__((format(printf, 3, 0)));

/// Ends the program with exit code `code` (gap8: SoC ctrl CORESTATUS; qemu: exit syscall).
void exit(int code) __attribute__((noreturn));

void* memcpy(void* dst, const void* src, size_t n);
void* memmove(void* dst, const void* src, size_t n);
void* memset(void* dst, int c, size_t n);
int memcmp(const void* a, const void* b, size_t n);
size_t strlen(const char* s);

#ifdef __cplusplus
}
#endif

#endif
