// The GDB remote protocol's framing (sim/debug/rsp_framing.h) and encodings (rsp_hex.h): packets cut out of
// any bytes, every malformed one reported and none held beyond the limit.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "sim/debug/rsp_framing.h"
#include "sim/debug/rsp_hex.h"

using namespace gap8::debug;
using Kind = RspEvent::Kind;

namespace {

std::vector<RspEvent> feed(RspFramer& f, const std::string& bytes) {
    std::vector<RspEvent> out;
    f.feed(bytes, out);
    return out;
}

} // namespace

TEST_CASE("rsp framing: a packet, acks and Ctrl-C, noise between them ignored", "[gdb]") {
    RspFramer f;
    const auto e = feed(f, "xx+" + frame_packet("qSupported:swbreak+") + "-\x03zz");
    REQUIRE(e.size() == 4);
    CHECK(e[0].kind == Kind::Ack);
    CHECK(e[1].kind == Kind::Packet);
    CHECK(e[1].payload == "qSupported:swbreak+");
    CHECK(e[2].kind == Kind::Nack);
    CHECK(e[3].kind == Kind::Interrupt);
    CHECK_FALSE(f.mid_packet());
}

TEST_CASE("rsp framing: a packet split across reads is one packet", "[gdb]") {
    RspFramer f;
    const std::string p = frame_packet("m1c000000,4");
    CHECK(feed(f, p.substr(0, 5)).empty());
    CHECK(f.mid_packet());
    CHECK(feed(f, p.substr(5, p.size() - 6)).empty());
    const auto e = feed(f, p.substr(p.size() - 1));
    REQUIRE(e.size() == 1);
    CHECK(e[0].payload == "m1c000000,4");
}

TEST_CASE("rsp framing: bad checksum, non-hex checksum, truncated and overlong packets are bad", "[gdb]") {
    RspFramer f(16);
    auto one = [&](const std::string& bytes) {
        const auto e = feed(f, bytes);
        REQUIRE(e.size() == 1);
        CHECK(e[0].kind == Kind::Bad);
        return e[0].payload;
    };
    CHECK(one("$g#00") == "bad checksum");
    CHECK(one("$g#6z") == "checksum is not two hex digits");
    CHECK(one("$" + std::string(17, 'a') + "#00") == "packet longer than 16 bytes");
    const auto e = feed(f, "$qSupp" + frame_packet("g"));
    REQUIRE(e.size() == 2);
    CHECK(e[0].payload == "truncated packet");
    CHECK(e[1].kind == Kind::Packet);
    CHECK(e[1].payload == "g");
    // A packet of exactly the limit is whole; the checksum still covers every byte.
    const auto ok = feed(f, frame_packet(std::string(16, 'b')));
    REQUIRE(ok.size() == 1);
    CHECK(ok[0].kind == Kind::Packet);
}

TEST_CASE("rsp encodings: hex, little-endian registers, X escapes, framing escapes", "[gdb]") {
    CHECK(parse_hex("1c0000a6") == 0x1c0000a6u);
    CHECK_FALSE(parse_hex("123456789"));
    CHECK_FALSE(parse_hex(""));
    CHECK_FALSE(parse_hex("12g"));
    CHECK(le32_hex(0x1c0000a6) == "a600001c");
    CHECK(parse_le32_hex("a600001c") == 0x1c0000a6u);
    CHECK_FALSE(parse_le32_hex("a600001"));
    CHECK(unescape_binary("a}\x03"
                          "b") == std::vector<uint8_t>{'a', '#', 'b'});
    CHECK_FALSE(unescape_binary("ab}"));
    CHECK(frame_packet("") == "$#00");
    CHECK(frame_packet("OK") == "$OK#9a");
    CHECK(frame_packet("a#b") == "$a}\x03"
                                 "b#43"); // the checksum is of the bytes sent, escapes included
}
