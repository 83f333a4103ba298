#pragma once
// The GDB remote serial protocol's framing: `$payload#cs` packets, the one-byte acks `+` and `-`, and the
// interrupt byte 0x03, cut out of whatever bytes arrive. Anything else between packets is ignored; a packet
// with a bad checksum, a non-hex checksum, a payload longer than the limit or a `$` before its end is
// reported (the server answers `-`, and GDB sends it again). Bounded: never holds more than the limit.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gap8::debug {

/// The largest payload accepted (and advertised as PacketSize, in qSupported).
inline constexpr size_t kMaxPacketBytes = 16384;

struct RspEvent {
    enum class Kind : uint8_t {
        Packet,    ///< a whole packet with a good checksum: `payload` (escapes left in)
        Interrupt, ///< 0x03 between packets (Ctrl-C)
        Ack,       ///< `+`
        Nack,      ///< `-`: resend the last reply
        Bad,       ///< a packet that cannot be used: `payload` says why
    };
    Kind kind = Kind::Packet;
    std::string payload;
};

class RspFramer {
  public:
    explicit RspFramer(size_t max_payload_bytes = kMaxPacketBytes) : max_(max_payload_bytes) {}
    /// Cuts `bytes` into events, appended to `out`; a packet may span several calls.
    void feed(std::string_view bytes, std::vector<RspEvent>& out);
    /// Inside a packet (a client that leaves now leaves it truncated).
    bool mid_packet() const { return state_ != State::Idle; }
    /// Forgets a partial packet (a new client starts clean).
    void reset();

  private:
    enum class State : uint8_t { Idle, Payload, Check1, Check2 };
    void finish(std::vector<RspEvent>& out);

    size_t max_;
    State state_ = State::Idle;
    std::string payload_;
    uint8_t sum_ = 0;
    bool overlong_ = false;
    int check_ = 0; ///< the checksum's digits read so far, -1 once one is not hex
};

} // namespace gap8::debug
