#include "sim/debug/gdb_server.h"

#include <array>
#include <charconv>
#include <stdexcept>
#include <utility> // before Boost 1.74's Asio, which uses std::exchange without it
#include <vector>

#include <boost/asio.hpp>
#include <fmt/format.h>

#include "sim/debug/rsp_framing.h"
#include "sim/debug/rsp_hex.h"

namespace gap8::debug {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

ListenAddress parse_listen_address(const std::string& text) {
    ListenAddress a;
    const size_t colon = text.rfind(':');
    std::string port = text;
    if (colon != std::string::npos) {
        a.host = text.substr(0, colon);
        port = text.substr(colon + 1);
        if (a.host.empty()) a.host = "127.0.0.1";
        if (a.host.size() > 2 && a.host.front() == '[' && a.host.back() == ']') // [::1]:1234
            a.host = a.host.substr(1, a.host.size() - 2);
    }
    unsigned value = 0;
    const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
    if (port.empty() || ec != std::errc() || end != port.data() + port.size() || value > 65535)
        throw std::invalid_argument(fmt::format("'{}' is not [HOST:]PORT with a port 0..65535", text));
    a.port = static_cast<uint16_t>(value);
    return a;
}

/// Everything the I/O thread touches: only it uses the socket (sends are posted to it).
struct GdbServer::Io {
    asio::io_context context;
    asio::executor_work_guard<asio::io_context::executor_type> work = asio::make_work_guard(context);
    tcp::acceptor acceptor{context};
    std::optional<tcp::socket> socket;
    std::array<char, 4096> buffer{};
    RspFramer framer;
    std::string last_sent; ///< resent on `-`
    bool closing = false;
};

GdbServer::GdbServer(const ListenAddress& address) : io_(std::make_unique<Io>()), host_(address.host) {
    const std::string where = fmt::format("{}:{}", address.host, address.port);
    try {
        tcp::resolver resolver(io_->context);
        const auto endpoints = resolver.resolve(address.host, std::to_string(address.port),
                                                tcp::resolver::numeric_service | tcp::resolver::passive);
        const tcp::endpoint endpoint = *endpoints.begin();
        io_->acceptor.open(endpoint.protocol());
        io_->acceptor.set_option(tcp::acceptor::reuse_address(true));
        io_->acceptor.bind(endpoint);
        io_->acceptor.listen(1);
        port_ = io_->acceptor.local_endpoint().port();
    } catch (const boost::system::system_error& e) {
        throw std::runtime_error(fmt::format("--gdb {}: cannot listen there: {}", where, e.code().message()));
    }
    auto accept = std::make_shared<std::function<void()>>();
    auto read = std::make_shared<std::function<void()>>();
    Io& io = *io_;
    auto write_raw = [&io](const std::string& bytes) {
        if (!io.socket) return;
        boost::system::error_code ec;
        asio::write(*io.socket, asio::buffer(bytes), ec); // a failure shows at the next read
    };
    auto drop = [this, &io, accept] {
        boost::system::error_code ec;
        io.socket->close(ec);
        io.socket.reset();
        push({ChannelEvent::Kind::Disconnected, {}});
        if (!io.closing) (*accept)();
    };
    *accept = [this, &io, read] {
        io.acceptor.async_accept([this, &io, read](const boost::system::error_code& ec, tcp::socket s) {
            if (ec) return; // the acceptor closed
            boost::system::error_code ignored;
            s.set_option(tcp::no_delay(true), ignored);
            io.socket.emplace(std::move(s));
            io.framer.reset();
            io.last_sent.clear();
            push({ChannelEvent::Kind::Connected, {}});
            (*read)();
        });
    };
    *read = [this, &io, read, drop, write_raw] {
        io.socket->async_read_some(
            asio::buffer(io.buffer),
            [this, &io, read, drop, write_raw](const boost::system::error_code& ec, size_t n) {
                if (ec) { // the client left (or the server closes): a packet it was sending is lost
                    drop();
                    return;
                }
                std::vector<RspEvent> events;
                io.framer.feed(std::string_view(io.buffer.data(), n), events);
                for (RspEvent& e : events) {
                    switch (e.kind) {
                    case RspEvent::Kind::Packet:
                        write_raw("+");
                        push({ChannelEvent::Kind::Packet, std::move(e.payload)});
                        break;
                    case RspEvent::Kind::Bad: write_raw("-"); break;
                    case RspEvent::Kind::Interrupt: push({ChannelEvent::Kind::Interrupt, {}}); break;
                    case RspEvent::Kind::Nack: write_raw(io.last_sent); break;
                    case RspEvent::Kind::Ack: break;
                    }
                }
                (*read)();
            });
    };
    (*accept)();
    // The handlers hold each other through these shared functions; the I/O thread's end breaks the cycle.
    thread_ = std::thread([this, accept, read]() mutable {
        io_->context.run();
        *accept = nullptr;
        *read = nullptr;
    });
}

GdbServer::~GdbServer() {
    asio::post(io_->context, [&io = *io_] {
        io.closing = true;
        boost::system::error_code ec;
        io.acceptor.close(ec);
        if (io.socket) io.socket->close(ec);
        io.work.reset();
    });
    thread_.join();
}

std::string GdbServer::address() const { return fmt::format("{}:{}", host_, port_); }

void GdbServer::push(ChannelEvent event) {
    {
        std::lock_guard lock(mutex_);
        events_.push_back(std::move(event));
    }
    attention_.store(true, std::memory_order_relaxed);
    ready_.notify_one();
}

ChannelEvent GdbServer::wait() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return !events_.empty(); });
    ChannelEvent e = std::move(events_.front());
    events_.pop_front();
    return e;
}

std::optional<ChannelEvent> GdbServer::wait_for(int timeout_ms) {
    std::unique_lock lock(mutex_);
    if (!ready_.wait_for(lock, std::chrono::milliseconds(timeout_ms), [&] { return !events_.empty(); }))
        return std::nullopt;
    ChannelEvent e = std::move(events_.front());
    events_.pop_front();
    return e;
}

std::optional<ChannelEvent> GdbServer::poll() { return wait_for(0); }

void GdbServer::send(std::string_view payload) {
    asio::post(io_->context, [&io = *io_, framed = frame_packet(payload)] {
        io.last_sent = framed;
        if (!io.socket) return;
        boost::system::error_code ec;
        asio::write(*io.socket, asio::buffer(framed), ec);
    });
}

void GdbServer::close_client() {
    asio::post(io_->context, [&io = *io_] {
        boost::system::error_code ec;
        if (io.socket) io.socket->shutdown(tcp::socket::shutdown_both, ec);
    });
}

} // namespace gap8::debug
