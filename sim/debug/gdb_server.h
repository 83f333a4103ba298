#pragma once
// The GDB server's connection, on Boost.Asio with its own I/O thread: it listens, accepts one client at a
// time (the next one after a client leaves, until the server is destroyed), answers the framing itself
// (`+` for a good packet, `-` for a bad one, the last reply again on `-`) and hands the simulation thread
// whole packets, Ctrl-C and the client's coming and going as events. Ctrl-C and a new client also raise
// attention(), which the simulation polls once per instruction while it runs.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

namespace gap8::debug {

struct ChannelEvent {
    enum class Kind : uint8_t { Connected, Packet, Interrupt, Disconnected };
    Kind kind = Kind::Packet;
    std::string payload; ///< Kind::Packet: the packet's payload
};

/// "[HOST:]PORT" of --gdb: 127.0.0.1 unless a host is named; port 0 lets the system choose one.
struct ListenAddress {
    std::string host = "127.0.0.1";
    uint16_t port = 0;
};
/// Parses "[HOST:]PORT"; std::invalid_argument with what is wrong.
ListenAddress parse_listen_address(const std::string& text);

class GdbServer {
  public:
    /// Listens on `address` and starts the I/O thread; std::runtime_error naming the address if it cannot.
    explicit GdbServer(const ListenAddress& address);
    ~GdbServer();
    GdbServer(const GdbServer&) = delete;
    GdbServer& operator=(const GdbServer&) = delete;

    /// "127.0.0.1:1234", the port the system chose included.
    std::string address() const;
    uint16_t port() const { return port_; }

    /// The next event, waiting for it.
    ChannelEvent wait();
    /// The next event waiting for up to `timeout_ms` ms, or nothing.
    std::optional<ChannelEvent> wait_for(int timeout_ms);
    /// The next event if one is there.
    std::optional<ChannelEvent> poll();
    /// Sends one packet (framed here), after every one sent before.
    void send(std::string_view payload);
    /// Ends the client's connection once everything sent is out (the server then accepts the next one).
    void close_client();
    /// Raised when an event arrives (cleared by take_attention()): cheap to test per instruction.
    bool attention() const { return attention_.load(std::memory_order_relaxed); }
    void clear_attention() { attention_.store(false, std::memory_order_relaxed); }

  private:
    struct Io;
    void push(ChannelEvent event);

    std::unique_ptr<Io> io_;
    uint16_t port_ = 0;
    std::string host_;
    std::mutex mutex_;
    std::condition_variable ready_;
    std::deque<ChannelEvent> events_;
    std::atomic<bool> attention_{false};
    std::thread thread_;
};

} // namespace gap8::debug
