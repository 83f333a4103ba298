/* CRC-32 (IEEE 802.3, reflected, poly 0xEDB88320) computed bitwise and with a
 * 256-entry table, and CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF), of the
 * standard check string "123456789" (check values 0xCBF43926 and 0x29B1), a
 * text and a generated 4 KiB buffer. Shifts, xor, byte loads, table loads. */
#include <gap8/runtime.h>

#include <stdint.h>

static uint32_t crc32_table[256];

static void crc32_make_table(void) {
    for (uint32_t i = 0; i < 256; i++) {
        uint32_t c = i;
        for (int k = 0; k < 8; k++)
            c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        crc32_table[i] = c;
    }
}

static uint32_t crc32_bitwise(const uint8_t* data, size_t len) {
    uint32_t crc = 0xFFFFFFFFu;
    for (size_t i = 0; i < len; i++) {
        crc ^= data[i];
        for (int k = 0; k < 8; k++)
            crc = (crc >> 1) ^ (0xEDB88320u & -(crc & 1));
    }
    return ~crc;
}

static uint32_t crc32_by_table(const uint8_t* data, size_t len) {
    uint32_t crc = 0xFFFFFFFFu;
    for (size_t i = 0; i < len; i++)
        crc = crc32_table[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
    return ~crc;
}

static uint16_t crc16_ccitt(const uint8_t* data, size_t len) {
    uint16_t crc = 0xFFFF;
    for (size_t i = 0; i < len; i++) {
        crc ^= (uint16_t)(data[i] << 8);
        for (int k = 0; k < 8; k++)
            crc = crc & 0x8000 ? (uint16_t)(crc << 1) ^ 0x1021 : (uint16_t)(crc << 1);
    }
    return crc;
}

static void report(const char* name, const uint8_t* data, size_t len) {
    uint32_t bitwise = crc32_bitwise(data, len), table = crc32_by_table(data, len);
    printf("%-10s len %4u: crc32 0x%08X (table 0x%08X, %s), crc16/ccitt 0x%04X\n", name, (unsigned)len,
           bitwise, table, bitwise == table ? "agree" : "DIFFER", crc16_ccitt(data, len));
}

static uint8_t buffer[4096];

int main(void) {
    crc32_make_table();
    printf("crc32 table[1] 0x%08X table[128] 0x%08X table[255] 0x%08X\n", crc32_table[1], crc32_table[128],
           crc32_table[255]);

    static const char check[] = "123456789";
    static const char text[] = "The quick brown fox jumps over the lazy dog";
    report("check", (const uint8_t*)check, sizeof check - 1);
    report("text", (const uint8_t*)text, sizeof text - 1);
    report("empty", (const uint8_t*)text, 0);

    uint32_t x = 0x2545F491u;
    for (size_t i = 0; i < sizeof buffer; i++) {
        x ^= x << 13; /* xorshift32 */
        x ^= x >> 17;
        x ^= x << 5;
        buffer[i] = (uint8_t)x;
    }
    report("xorshift", buffer, sizeof buffer);
    report("xorshift+1", buffer + 1, sizeof buffer - 1);

    int ok = crc32_bitwise((const uint8_t*)check, 9) == 0xCBF43926u &&
             crc16_ccitt((const uint8_t*)check, 9) == 0x29B1;
    printf("check values %s\n", ok ? "ok" : "WRONG");
    return ok ? 0 : 1;
}
