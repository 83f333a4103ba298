#include "sim/periph/stdout_device.h"

namespace gap8 {

bool StdoutDevice::access(MemRequest& r) {
    if (!r.is_write) {
        r.data = 0;
        return true;
    }
    std::string& line = pending_[r.offset & ~7u];
    char c = static_cast<char>(r.data & 0xFF);
    line.push_back(c);
    if (c == '\n') {
        emit(line);
        line.clear();
    }
    return true;
}

void StdoutDevice::emit(const std::string& text) {
    output_ += text;
    if (echo_) echo_->write(text.data(), static_cast<std::streamsize>(text.size())).flush();
}

void StdoutDevice::flush() {
    for (auto& [offset, line] : pending_) {
        if (!line.empty()) emit(line);
        line.clear();
    }
}

} // namespace gap8
