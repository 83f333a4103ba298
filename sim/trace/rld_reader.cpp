// .rld reader: lead-in, comment, channel table and the consistency rules, then block by block.
#include "sim/trace/rld_reader.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <set>

namespace gap8::trace {

namespace {

uint64_t get_le(const uint8_t* p, int bytes) {
    uint64_t v = 0;
    for (int i = bytes - 1; i >= 0; --i)
        v = v << 8 | p[i];
    return v;
}

int64_t get_signed(const uint8_t* p, int bytes) {
    uint64_t v = get_le(p, bytes);
    if (bytes < 8 && (v >> (8 * bytes - 1)) & 1) v |= ~0ull << (8 * bytes);
    return (int64_t)v;
}

std::string hex(uint64_t v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%llx", (unsigned long long)v);
    return buf;
}

} // namespace

RldError::RldError(const std::string& file_, uint64_t offset_, const std::string& rule_)
    : TraceError(file_ + ": byte " + std::to_string(offset_) + ": " + rule_), file(file_), offset(offset_),
      rule(rule_) {}

RldReader::RldReader(const std::string& path) : name_(path) {
    auto f = std::make_unique<std::ifstream>(path, std::ios::binary | std::ios::ate);
    if (!*f) throw TraceError(path + ": cannot open: " + std::strerror(errno));
    size_ = (uint64_t)f->tellg();
    f->seekg(0);
    in_ = std::move(f);
    parse_header();
}

RldReader::RldReader(std::unique_ptr<std::istream> in, uint64_t size, std::string name)
    : in_(std::move(in)), size_(size), name_(std::move(name)) {
    parse_header();
}

void RldReader::fail(uint64_t offset, const std::string& rule) const { throw RldError(name_, offset, rule); }

void RldReader::parse_header() {
    uint8_t lead[kLeadInBytes] = {};
    size_t got = (size_t)std::min<uint64_t>(size_, kLeadInBytes);
    if (!in_->read((char*)lead, (std::streamsize)got)) fail(0, "read error");
    uint32_t magic = (uint32_t)get_le(lead, 4);
    if (magic == kRldOldMagic)
        fail(0, "bad magic: version-1 magic \"BLR%\" (file version 1 is not supported)");
    if (magic != kRldMagic || got < 4)
        fail(0, "bad magic " + hex(magic) + " (an .rld file starts with \"%RLD\")");
    if (got < kLeadInBytes)
        fail(size_, "truncated header: the file has " + std::to_string(size_) +
                        " bytes, the lead-in alone needs 56");
    info_.file_version = (uint16_t)get_le(lead + 4, 2);
    if (info_.file_version < 2 || info_.file_version > 4)
        fail(4, "unknown file version " + std::to_string(info_.file_version) + " (supported: 2, 3, 4)");
    counts_.header_length = (uint16_t)get_le(lead + 6, 2);
    info_.block_size = (uint32_t)get_le(lead + 8, 4);
    counts_.block_count = (uint32_t)get_le(lead + 12, 4);
    counts_.sample_count = get_le(lead + 16, 8);
    info_.sample_rate_Hz = (uint16_t)get_le(lead + 24, 2);
    if (info_.sample_rate_Hz == 0 || info_.sample_rate_Hz > 64000)
        fail(24, "sample rate " + std::to_string(info_.sample_rate_Hz) +
                     " Sps (the logger samples at 1 ... 64000)");
    std::memcpy(info_.mac.data(), lead + 26, 6);
    info_.start_sec = (int64_t)get_le(lead + 32, 8);
    info_.start_nsec = (int64_t)get_le(lead + 40, 8);
    counts_.comment_length = (uint32_t)get_le(lead + 48, 4);
    counts_.binary_count = (uint16_t)get_le(lead + 52, 2);
    counts_.analog_count = (uint16_t)get_le(lead + 54, 2);

    // Rule 6: the lead-in, comment and channel table end exactly at header_length.
    uint64_t channels = counts_.binary_count + counts_.analog_count;
    uint64_t table_end = kLeadInBytes + (uint64_t)counts_.comment_length + kChannelEntryBytes * channels;
    if (table_end != counts_.header_length)
        fail(6, "header length mismatch: header_length " + std::to_string(counts_.header_length) +
                    " but lead-in + comment (" + std::to_string(counts_.comment_length) + ") + " +
                    std::to_string(channels) + " channels end at " + std::to_string(table_end));
    if (table_end > size_) fail(size_, "truncated header: it needs " + std::to_string(table_end) + " bytes");
    if (channels == 0) fail(52, "no channels");
    if (counts_.comment_length % 4 != 0)
        warnings_.push_back("comment length " + std::to_string(counts_.comment_length) + " unaligned");

    std::vector<uint8_t> rest(table_end - kLeadInBytes);
    if (!in_->read((char*)rest.data(), (std::streamsize)rest.size())) fail(kLeadInBytes, "read error");
    const uint8_t* comment = rest.data();
    size_t len = 0;
    while (len < counts_.comment_length && comment[len])
        ++len;
    for (size_t i = 0; i < len; ++i)
        if (comment[i] >= 0x80) fail(kLeadInBytes + i, "comment is not ASCII");
    info_.comment.assign((const char*)comment, len);

    std::set<std::string> names;
    for (size_t i = 0; i < channels; ++i) {
        uint64_t at = kLeadInBytes + counts_.comment_length + kChannelEntryBytes * i;
        const uint8_t* e = rest.data() + (at - kLeadInBytes);
        Channel ch;
        uint32_t unit = (uint32_t)get_le(e, 4);
        if (!is_known_unit(unit))
            fail(at, "unknown unit " + std::to_string(unit) + " in channel " + std::to_string(i));
        ch.unit = Unit(unit);
        ch.scale = (int32_t)get_le(e + 4, 4);
        size_t data_size = get_le(e + 8, 2);
        uint16_t link = (uint16_t)get_le(e + 10, 2);
        size_t n = 0;
        while (n < kChannelNameBytes && e[12 + n])
            ++n;
        ch.name.assign((const char*)e + 12, n);
        for (char c : ch.name)
            if ((uint8_t)c >= 0x7F || (uint8_t)c < 0x20)
                fail(at + 12, "channel " + std::to_string(i) + ": name is not printable ASCII");
        std::string where = "channel " + std::to_string(i) + " '" + ch.name + "': ";
        if (ch.name.empty()) fail(at + 12, where + "empty name");
        if (!names.insert(ch.name).second) fail(at + 12, where + "duplicate channel name");
        bool should_be_binary = i < counts_.binary_count;
        if (ch.binary() != should_be_binary)
            fail(at, where + (should_be_binary ? "the first channel_bin_count channels must be binary"
                                               : "a binary unit after the binary channels"));
        // Only rl_file.h's scales: any other exponent makes values of 10^±2^31 (inf in `info`, and
        // gigabytes of digits in a CSV) out of a few bytes.
        if (!is_known_scale(ch.scale))
            fail(at + 4, where + "scale " + std::to_string(ch.scale) + " is not one the format defines (" +
                             known_scales_text() + ")");
        if (ch.binary() && ch.scale != 0)
            fail(at + 4, where + "scale " + std::to_string(ch.scale) + ": a binary channel has scale 0");
        if (ch.binary() ? data_size != 0
                        : (data_size != 1 && data_size != 2 && data_size != 4 && data_size != 8))
            fail(at + 8, where + "data size " + std::to_string(data_size) +
                             (ch.binary() ? " (binary channels have 0)" : " (analog: 1, 2, 4 or 8)"));
        counts_.raw_links.push_back(link);
        if (link != kNoLink) {
            // Version 2 stores links 1-based; from version 3 on they are 0-based.
            uint32_t index = info_.file_version <= 2 ? link - 1u : link;
            if (index >= counts_.binary_count)
                fail(at + 10, where + "valid link " + std::to_string(link) + " is not a binary channel");
            ch.link = (uint16_t)index;
        }
        data_sizes_.push_back(data_size);
        info_.channels.push_back(std::move(ch));
    }

    // Rules 2-4: block and sample counts, then the exact file size.
    if (info_.block_size == 0) fail(8, "data block size 0");
    // ceil(sample_count / block_size) in 128 bits: sample_count + block_size - 1 wraps in 64 for a
    // sample_count near 2^64, and 2^64 - 1 samples would then "need" 0 blocks. The quotient fits 64 bits.
    const auto blocks_needed =
        (uint64_t)(((unsigned __int128)counts_.sample_count + info_.block_size - 1) / info_.block_size);
    if (blocks_needed != counts_.block_count)
        fail(12, "inconsistent number of samples: sample_count " + std::to_string(counts_.sample_count) +
                     " needs " + std::to_string(blocks_needed) + " blocks of " +
                     std::to_string(info_.block_size) + ", block_count is " +
                     std::to_string(counts_.block_count));
    if (counts_.sample_count < (uint64_t)info_.block_size * counts_.block_count) {
        warnings_.push_back("skipping incomplete data block " + std::to_string(counts_.block_count - 1));
        --counts_.block_count;
        counts_.sample_count = (uint64_t)info_.block_size * counts_.block_count;
    }
    uint64_t row = 4 * ((counts_.binary_count + 31) / 32);
    for (size_t s : data_sizes_)
        row += s;
    unsigned __int128 block = kBlockTimestampBytes + (unsigned __int128)info_.block_size * row;
    unsigned __int128 expected = counts_.header_length + block * counts_.block_count;
    if (expected != size_) {
        bool shorter = size_ < expected;
        fail(size_, std::string(shorter ? "truncated data" : "trailing bytes after the last block") +
                        ": file size " + std::to_string(size_) + " but the header needs " +
                        std::to_string((uint64_t)std::min<unsigned __int128>(expected, UINT64_MAX)) + " (" +
                        std::to_string(counts_.block_count) + " blocks of " +
                        std::to_string((uint64_t)block) + " bytes)");
    }
    // Allocated at the first block: with zero blocks the block size is not backed by the file size.
    block_bytes_ = counts_.block_count ? (size_t)block : 0;
}

void RldReader::read_block() {
    block_.resize(block_bytes_);
    uint64_t at = counts_.header_length + block_index_ * block_.size();
    if (!in_->read((char*)block_.data(), (std::streamsize)block_.size()))
        fail(at, "truncated data: read error");
    const uint8_t* p = block_.data();
    time_ = {(int64_t)get_le(p, 8), (int64_t)get_le(p + 8, 8), (int64_t)get_le(p + 16, 8),
             (int64_t)get_le(p + 24, 8)};
    if (block_index_ == 0) first_time_ = time_;
    block_loaded_ = true;
    row_in_block_ = 0;
}

bool RldReader::next_row(std::vector<int64_t>& row) {
    if (block_loaded_ && row_in_block_ == info_.block_size) {
        block_loaded_ = false;
        ++block_index_;
    }
    if (block_index_ >= counts_.block_count) return false;
    if (!block_loaded_) read_block();
    size_t nb = counts_.binary_count, words = (nb + 31) / 32;
    size_t row_size = (block_.size() - kBlockTimestampBytes) / info_.block_size;
    const uint8_t* p = block_.data() + kBlockTimestampBytes + row_in_block_ * row_size;
    row.resize(info_.channels.size());
    // Only the bits of declared channels count: old files have junk in the unused bits.
    for (size_t k = 0; k < nb; ++k)
        row[k] = (get_le(p + 4 * (k / 32), 4) >> (k % 32)) & 1;
    if (nb % 32 && !junk_bits_ && get_le(p + 4 * (words - 1), 4) >> (nb % 32)) {
        junk_bits_ = true;
        warnings_.push_back("unused bits of the binary word are set (ignored), first in block " +
                            std::to_string(block_index_));
    }
    p += 4 * words;
    for (size_t k = nb; k < row.size(); ++k) {
        row[k] = get_signed(p, (int)data_sizes_[k]);
        p += data_sizes_[k];
    }
    ++row_in_block_;
    return true;
}

} // namespace gap8::trace
