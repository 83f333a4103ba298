#include "sim/debug/rsp_framing.h"

#include "sim/debug/rsp_hex.h"

namespace gap8::debug {

void RspFramer::reset() {
    state_ = State::Idle;
    payload_.clear();
    sum_ = 0;
    overlong_ = false;
    check_ = 0;
}

void RspFramer::finish(std::vector<RspEvent>& out) {
    if (overlong_)
        out.push_back({RspEvent::Kind::Bad, "packet longer than " + std::to_string(max_) + " bytes"});
    else if (check_ < 0)
        out.push_back({RspEvent::Kind::Bad, "checksum is not two hex digits"});
    else if (static_cast<uint8_t>(check_) != sum_)
        out.push_back({RspEvent::Kind::Bad, "bad checksum"});
    else
        out.push_back({RspEvent::Kind::Packet, std::move(payload_)});
    reset();
}

void RspFramer::feed(std::string_view bytes, std::vector<RspEvent>& out) {
    for (const char c : bytes) {
        switch (state_) {
        case State::Idle:
            if (c == '$')
                state_ = State::Payload;
            else if (c == '\x03')
                out.push_back({RspEvent::Kind::Interrupt, {}});
            else if (c == '+')
                out.push_back({RspEvent::Kind::Ack, {}});
            else if (c == '-')
                out.push_back({RspEvent::Kind::Nack, {}});
            break; // anything else between packets is noise
        case State::Payload:
            if (c == '#') {
                state_ = State::Check1;
            } else if (c == '$') { // a new packet before this one ended: this one is lost
                out.push_back({RspEvent::Kind::Bad, "truncated packet"});
                reset();
                state_ = State::Payload;
            } else {
                sum_ = static_cast<uint8_t>(sum_ + static_cast<uint8_t>(c));
                if (payload_.size() < max_)
                    payload_ += c;
                else
                    overlong_ = true;
            }
            break;
        case State::Check1:
        case State::Check2: {
            const int digit = hex_digit(c);
            if (digit < 0 || check_ < 0)
                check_ = -1;
            else
                check_ = check_ * 16 + digit;
            if (state_ == State::Check1)
                state_ = State::Check2;
            else
                finish(out);
            break;
        }
        }
    }
}

} // namespace gap8::debug
