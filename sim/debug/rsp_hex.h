#pragma once
// The GDB remote protocol's encodings: hex digits and numbers, little-endian register values, the binary
// escape of `X` packets, and a reply framed with its checksum.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gap8::debug {

/// 0..15, or -1 for a character that is not a hex digit.
int hex_digit(char c);
/// A hex number of at most 8 digits (32 bits) that is all of `text`, or nothing.
std::optional<uint32_t> parse_hex(std::string_view text);
/// Hex pairs into bytes; nothing if a digit is bad or the length is odd.
std::optional<std::vector<uint8_t>> parse_hex_bytes(std::string_view text);
/// Two lower-case hex digits per byte.
std::string to_hex(const uint8_t* bytes, size_t count);
std::string to_hex(std::string_view text);
/// A 32-bit value as the target stores it (little-endian), 8 hex digits.
std::string le32_hex(uint32_t value);
/// 8 hex digits, little-endian, back to the value; nothing if malformed.
std::optional<uint32_t> parse_le32_hex(std::string_view text);
/// The binary data of an `X` packet with its escapes (`}` then byte ^ 0x20) undone; nothing if it ends in
/// `}`.
std::optional<std::vector<uint8_t>> unescape_binary(std::string_view data);
/// `$payload#cs`, the payload's `$ # } *` escaped.
std::string frame_packet(std::string_view payload);
/// Splits `text` at every `sep`.
std::vector<std::string_view> split(std::string_view text, char sep);

} // namespace gap8::debug
