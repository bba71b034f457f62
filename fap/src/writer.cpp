#include "fapgen/fap/writer.hpp"

#include "fapgen/fap/reader.hpp"
#include "fapgen/fap/utf8.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <stdexcept>
#include <vector>

namespace fapgen::fap {

std::string compatible_name(std::string_view name) {
    std::string out;
    for (char c : name) {
        bool space = c == ' ' || c == '\t' || static_cast<unsigned char>(c) < 0x20;
        out += space ? '_' : c;
    }
    return out.empty() ? std::string("fapgen") : out;
}

namespace {

// The frame rate as written: integral rates without a decimal point ("25", not "25.0").
std::string format_frame_rate(double fps) {
    if (fps == std::floor(fps)) return fmt::format("{}", static_cast<std::int64_t>(fps));
    return fmt::format("{}", fps);
}

} // namespace

std::size_t max_name_length(double frame_rate) {
    // "2.1 NAME FPS COUNT": the version, three spaces, the rate and the longest count.
    const std::size_t rest = std::string_view("2.1").size() + 3 +
                             format_frame_rate(frame_rate).size() +
                             fmt::formatted_size("{}", kMaxFrameCount);
    return std::min(kMaxHeaderLength - rest, kMaxNameLength);
}

std::string compatible_name(std::string_view name, double frame_rate) {
    const std::string whole = compatible_name(name);
    const std::size_t limit = max_name_length(frame_rate);
    if (whole.size() <= limit) return whole;
    std::string out;
    for (std::string_view piece : utf8::split(whole)) {
        if (out.size() + piece.size() > limit) break;
        out += piece;
    }
    return out;
}

namespace {

// Writes " " and v in decimal at p, as std::to_chars writes it, and returns the end; values
// under 10000 (nearly all FAP values in MNS, MW and AU) without the general routine.
inline char* put_token(char* p, std::int64_t v) {
    *p++ = ' ';
    std::uint64_t u = static_cast<std::uint64_t>(v);
    if (v < 0) {
        *p++ = '-';
        u = 0 - u;
    }
    if (u >= 10000) return std::to_chars(p, p + 20, u).ptr;
    const auto digit = [](std::uint64_t d) { return static_cast<char>('0' + d); };
    if (u >= 1000) *p++ = digit(u / 1000);
    if (u >= 100) *p++ = digit(u / 100 % 10);
    if (u >= 10) *p++ = digit(u / 10 % 10);
    *p++ = digit(u % 10);
    return p;
}

} // namespace

struct Writer::Impl {
    std::ostream& out;
    Header header;
    WriteOptions options;
    WriteReport report;
    double divisor = 1.0; // of every low-level value (VREng's reading of version 2.0)
    std::int64_t next_index = 0;
    Mask last_mask; // the mask line of the last frame, kept: masks rarely change
    std::string mask_line;
    std::vector<int> low_level; // the low-level FAPs (3..68) last_mask animates, in order
    bool finished = false;
    // Frames waiting to be written, flushed in blocks. A frame's two lines take at most
    // kFrameMax characters: the mask line, the frame number, and a sign and 19 digits for each
    // of at most 76 value tokens (66 FAPs, FAP 1 as 4 and FAP 2 as 6).
    static constexpr std::size_t kBlock = 1 << 16;
    static constexpr std::size_t kFrameMax = 2 * kFapCount + 21 + 76 * 21 + 1;
    std::vector<char> buffer = std::vector<char>(kBlock + kFrameMax);
    char* end = buffer.data(); // where the next character goes

    Impl(std::ostream& o, Header h, WriteOptions opts)
        : out(o), header(std::move(h)), options(opts) {
        if (header.frame_count < 0 || header.frame_count > kMaxFrameCount)
            throw std::invalid_argument(fmt::format("fap::Writer: frame count {} outside 0..{}",
                                                    header.frame_count, kMaxFrameCount));
        if (!(header.frame_rate >= kMinFrameRate && header.frame_rate <= kMaxFrameRate))
            throw std::invalid_argument(fmt::format("fap::Writer: frame rate {} outside [{}, {}]",
                                                    header.frame_rate, kMinFrameRate,
                                                    kMaxFrameRate));
        std::string name = compatible_name(header.name);
        report.name_changed = name != header.name;
        std::string fitted = compatible_name(name, header.frame_rate);
        report.name_shortened = fitted != name;
        report.version_changed = header.version != "2.1";
        if (is_version_2_0(header.version) && options.version_2_0 == Version20Reading::vreng) {
            divisor = kVrengVersion20Divisor;
            report.values_divided = true;
        }
        header.name = std::move(fitted);
        header.version = "2.1";
        out << header_line(header);
        set_mask_line(Mask{});
    }

    void set_mask_line(const Mask& mask) {
        last_mask = mask;
        mask_line.clear();
        for (int fap = 1; fap <= kFapCount; ++fap) {
            if (fap > 1) mask_line += ' ';
            mask_line += mask.test(fap) ? '1' : '0';
        }
        mask_line += '\n';
        low_level.clear();
        for (int fap = 3; fap <= kFapCount; ++fap)
            if (mask.test(fap)) low_level.push_back(fap);
    }

    void put_int(std::int64_t v) { end = put_token(end, v); }

    void flush_buffer() {
        out.write(buffer.data(), end - buffer.data());
        end = buffer.data();
    }

    bool one_token_high_level() const {
        return options.target == Player::vreng || options.target == Player::greta_java;
    }

    // A value that is not whole or not in range: rounded, or refused.
    void put_rounded(double v) {
        const double rounded = round_value(v);
        if (!(std::abs(rounded) <= kMaxValue))
            throw std::invalid_argument(fmt::format(
                "fap::Writer: value {} beyond the +/-{} that players read", v, kMaxValue));
        if (rounded != v) ++report.values_rounded;
        put_int(static_cast<std::int64_t>(rounded));
    }

    void emit(const Frame& source) {
        Mask mask = source.mask;
        const bool high_level = mask.test(kVisemeFap) || mask.test(kExpressionFap);
        if (high_level && !options.target && !options.keep_high_level) {
            mask.set(kVisemeFap, false);
            mask.set(kExpressionFap, false);
            ++report.high_level_dropped;
        } else if (high_level && options.target == Player::greta &&
                   next_index >= kGretaHighLevelFrames) {
            mask.set(kVisemeFap, false);
            mask.set(kExpressionFap, false);
            ++report.high_level_past_limit;
        } else if (high_level && one_token_high_level()) {
            ++report.high_level_narrowed;
        }
        if (!(mask == last_mask)) set_mask_line(mask);
        std::memcpy(end, mask_line.data(), mask_line.size());
        end += mask_line.size();
        end = std::to_chars(end, end + 20, next_index).ptr;
        const bool narrow = one_token_high_level();
        if (mask.test(kVisemeFap)) {
            const Viseme& v = source.viseme;
            if (narrow)
                put_int(v.select1);
            else
                for (int field : {v.select1, v.select2, v.blend, v.def})
                    put_int(field);
        }
        if (mask.test(kExpressionFap)) {
            const Expression& e = source.expression;
            if (narrow)
                put_int(e.select1);
            else
                for (int field :
                     {e.select1, e.intensity1, e.select2, e.intensity2, e.init_face, e.def})
                    put_int(field);
        }
        // Most values come already whole and in range: written as they are.
        char* p = end;
        for (int fap : low_level) {
            const double v = divisor == 1.0 ? source.value(fap) : source.value(fap) / divisor;
            if (v >= -kMaxValue && v <= kMaxValue) {
                const auto whole = static_cast<std::int64_t>(v);
                if (static_cast<double>(whole) == v) {
                    p = put_token(p, whole);
                    continue;
                }
            }
            end = p;
            put_rounded(v);
            p = end;
        }
        *p++ = '\n';
        end = p;
        if (static_cast<std::size_t>(end - buffer.data()) >= kBlock) flush_buffer();
        ++next_index;
    }

    void fill_to(std::int64_t index) {
        const Frame empty;
        while (next_index < index) {
            emit(empty);
            ++report.frames_filled;
        }
    }

    void write(const Frame& frame) {
        if (finished) throw std::logic_error("fap::Writer: write after finish");
        if (frame.index < next_index)
            throw std::invalid_argument(fmt::format("fap::Writer: frame {} written after frame {}",
                                                    frame.index, next_index - 1));
        if (frame.index >= header.frame_count)
            throw std::invalid_argument(
                fmt::format("fap::Writer: frame {} beyond the frame count {}", frame.index,
                            header.frame_count));
        fill_to(frame.index);
        emit(frame);
    }

    // A live stream (announcing kMaxFrameCount) ends after its last frame.
    const WriteReport& finish() {
        return finish_at(header.frame_count == kMaxFrameCount ? next_index : header.frame_count);
    }

    const WriteReport& finish_at(std::int64_t frames) {
        if (frames < next_index || frames > header.frame_count)
            throw std::invalid_argument(fmt::format(
                "fap::Writer: ending at {} frames, after frame {} of a header announcing {}",
                frames, next_index - 1, header.frame_count));
        if (!finished) {
            fill_to(frames);
            flush_buffer();
            out.flush();
            finished = true;
        }
        if (!out) throw std::runtime_error("cannot write the stream (disk full or closed?)");
        return report;
    }
};

Writer::Writer(std::ostream& out, Header header, WriteOptions options)
    : impl_(std::make_unique<Impl>(out, std::move(header), options)) {}

Writer::~Writer() = default;

const Header& Writer::header() const {
    return impl_->header;
}

void Writer::write(const Frame& frame) {
    impl_->write(frame);
}

const WriteReport& Writer::finish() {
    return impl_->finish();
}

const WriteReport& Writer::finish(std::int64_t frame_count) {
    return impl_->finish_at(frame_count);
}

void Writer::flush() {
    impl_->flush_buffer();
    impl_->out.flush();
    if (!impl_->out) throw std::runtime_error("cannot write the stream (disk full or closed?)");
}

std::string header_line(const Header& header) {
    return fmt::format("{} {} {} {}\n", "2.1", compatible_name(header.name, header.frame_rate),
                       format_frame_rate(header.frame_rate), header.frame_count);
}

} // namespace fapgen::fap
