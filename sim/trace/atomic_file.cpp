#include "sim/trace/atomic_file.h"

#include <cerrno>
#include <cstring>

#include "sim/trace/power_trace.h"

namespace gap8::trace {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), partial_(path_ + ".partial") {
    file_ = std::fopen(partial_.c_str(), "wb");
    if (!file_) throw TraceError(partial_ + ": cannot open for writing: " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
    if (file_) {
        std::fclose(file_);
        std::remove(partial_.c_str());
    }
}

void AtomicFile::write(const std::string& text) {
    if (!file_ || std::fwrite(text.data(), 1, text.size(), file_) != text.size())
        throw TraceError(path_ + ": write error");
}

void AtomicFile::commit() {
    if (!file_) throw TraceError(path_ + ": committed twice");
    bool ok = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!ok) {
        std::remove(partial_.c_str());
        throw TraceError(path_ + ": write error at close");
    }
    if (std::rename(partial_.c_str(), path_.c_str()) != 0)
        throw TraceError(path_ + ": cannot rename " + partial_ + ": " + std::strerror(errno));
}

} // namespace gap8::trace
