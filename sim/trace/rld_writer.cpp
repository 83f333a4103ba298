// Streaming .rld writer: header with zero counts first, then each block's timestamps and rows as they come
// (one row in memory, whatever the block size), counts at the end.
#include "sim/trace/rld_writer.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <unistd.h>

#include <fmt/format.h>

#include "sim/trace/rld_format.h"

namespace gap8::trace {

void put_le(std::vector<uint8_t>& out, uint64_t value, int bytes) {
    for (int i = 0; i < bytes; ++i)
        out.push_back(uint8_t(value >> (8 * i)));
}

RldWriter::RldWriter(std::string path, TraceInfo info, TailPolicy tail)
    : path_(std::move(path)), info_(std::move(info)), tail_(tail) {
    check_writable(info_, path_);
    file_ = std::make_unique<AtomicFile>(path_);
    row_.reserve(row_bytes(info_));
    write_header();
}

void RldWriter::fail(const std::string& what) {
    file_.reset(); // removes PATH.partial
    throw TraceError(path_ + ": " + what);
}

void RldWriter::write_header() {
    std::vector<uint8_t> h;
    size_t nb = info_.binary_count(), na = info_.channels.size() - nb;
    uint64_t samples = blocks_ * info_.block_size;
    put_le(h, kRldMagic, 4);
    put_le(h, info_.file_version, 2);
    put_le(h, header_bytes(info_), 2);
    put_le(h, info_.block_size, 4);
    put_le(h, blocks_, 4);
    put_le(h, samples, 8);
    put_le(h, info_.sample_rate_Hz, 2);
    h.insert(h.end(), info_.mac.begin(), info_.mac.end());
    put_le(h, (uint64_t)info_.start_sec, 8);
    put_le(h, (uint64_t)info_.start_nsec, 8);
    size_t comment_bytes = comment_field_bytes(info_.comment);
    put_le(h, comment_bytes, 4);
    put_le(h, nb, 2);
    put_le(h, na, 2);
    h.insert(h.end(), info_.comment.begin(), info_.comment.end());
    h.resize(kLeadInBytes + comment_bytes, 0);
    for (const Channel& ch : info_.channels) {
        put_le(h, (uint32_t)ch.unit, 4);
        put_le(h, (uint32_t)ch.scale, 4);
        put_le(h, ch.binary() ? 0 : 4, 2);
        put_le(h, ch.link, 2);
        size_t at = h.size();
        h.resize(at + kChannelNameBytes, 0);
        std::memcpy(h.data() + at, ch.name.data(), ch.name.size());
    }
    file_->seek(0);
    file_->write(h.data(), h.size());
}

void RldWriter::add_row(std::span<const int64_t> row) {
    if (!file_) throw TraceError(path_ + ": add_row after finish() or an error");
    if (row.size() != info_.channels.size())
        fail(fmt::format("sample has {} values for {} channels", row.size(), info_.channels.size()));
    if (rows_in_block_ == 0) {
        BlockTime t = block_time(info_, blocks_);
        row_.clear();
        for (int64_t v : {t.realtime_sec, t.realtime_nsec, t.monotonic_sec, t.monotonic_nsec})
            put_le(row_, (uint64_t)v, 8);
        file_->write(row_.data(), row_.size());
    }
    row_.clear();
    size_t nb = info_.binary_count();
    for (size_t w = 0; w < nb; w += 32) {
        uint32_t word = 0;
        for (size_t k = w; k < nb && k < w + 32; ++k)
            word |= uint32_t(row[k] != 0) << (k - w);
        put_le(row_, word, 4);
    }
    for (size_t k = nb; k < row.size(); ++k) {
        if (row[k] < INT32_MIN || row[k] > INT32_MAX)
            fail(fmt::format("sample {} of channel '{}': {} does not fit the 32-bit value of the format",
                             samples_written() + rows_in_block_, info_.channels[k].name, row[k]));
        put_le(row_, (uint32_t)row[k], 4);
    }
    file_->write(row_.data(), row_.size());
    last_row_.assign(row.begin(), row.end());
    if (++rows_in_block_ == info_.block_size) {
        ++blocks_;
        rows_in_block_ = 0;
    }
}

void RldWriter::drop_partial_block() {
    // The partial block's rows are in the file already: cut it back to the last full block.
    const uint64_t size = header_bytes(info_) + blocks_ * block_bytes(info_);
    std::FILE* f = file_->get();
    if (std::fflush(f) != 0 || ::ftruncate(fileno(f), (off_t)size) != 0)
        fail(fmt::format("cannot drop the last partial block: {}", std::strerror(errno)));
    rows_in_block_ = 0;
}

void RldWriter::finish() {
    if (!file_) throw TraceError(path_ + ": finish() after an error or a second time");
    if (rows_in_block_ > 0) {
        tail_samples_ = tail_ == TailPolicy::Drop ? rows_in_block_ : info_.block_size - rows_in_block_;
        if (tail_ == TailPolicy::Drop)
            drop_partial_block();
        else
            while (rows_in_block_ > 0)
                add_row(std::vector<int64_t>(last_row_));
    }
    write_header();
    std::unique_ptr<AtomicFile> file = std::move(file_);
    file->commit();
}

} // namespace gap8::trace
