#include "fapgen/fap/writer.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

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

struct Writer::Impl {
    std::ostream& out;
    Header header;
    WriteOptions options;
    WriteReport report;
    std::int64_t next_index = 0;
    std::string buffer; // one frame's two lines, reused
    bool finished = false;

    Impl(std::ostream& o, Header h, WriteOptions opts)
        : out(o), header(std::move(h)), options(opts) {
        if (header.frame_count < 0 || header.frame_count > kMaxFrameCount)
            throw std::invalid_argument(fmt::format("fap::Writer: frame count {} outside 0..{}",
                                                    header.frame_count, kMaxFrameCount));
        if (!(header.frame_rate > 0 && header.frame_rate <= 1000))
            throw std::invalid_argument(
                fmt::format("fap::Writer: frame rate {} outside (0, 1000]", header.frame_rate));
        std::string name = compatible_name(header.name);
        report.name_changed = name != header.name;
        report.version_changed = header.version != "2.1";
        header.name = std::move(name);
        header.version = "2.1";
        out << fmt::format("{} {} {} {}\n", header.version, header.name,
                           format_frame_rate(header.frame_rate), header.frame_count);
    }

    bool one_token_high_level() const {
        return options.target == Player::vreng || options.target == Player::greta_java;
    }

    void put_value(double v) {
        const double rounded = std::round(v);
        if (!(std::abs(rounded) <= kMaxValue))
            throw std::invalid_argument(fmt::format(
                "fap::Writer: value {} beyond the +/-{} that players read", v, kMaxValue));
        if (rounded != v) ++report.values_rounded;
        fmt::format_to(std::back_inserter(buffer), " {}", static_cast<std::int64_t>(rounded));
    }

    void emit(const Frame& source) {
        Mask mask = source.mask;
        const bool high_level = mask.test(kVisemeFap) || mask.test(kExpressionFap);
        if (high_level && !options.target) {
            mask.set(kVisemeFap, false);
            mask.set(kExpressionFap, false);
            ++report.high_level_dropped;
        } else if (high_level && one_token_high_level()) {
            ++report.high_level_narrowed;
        }
        buffer.clear();
        for (int fap = 1; fap <= kFapCount; ++fap) {
            if (fap > 1) buffer += ' ';
            buffer += mask.test(fap) ? '1' : '0';
        }
        fmt::format_to(std::back_inserter(buffer), "\n{}", next_index);
        const bool narrow = one_token_high_level();
        if (mask.test(kVisemeFap)) {
            const Viseme& v = source.viseme;
            if (narrow)
                fmt::format_to(std::back_inserter(buffer), " {}", v.select1);
            else
                fmt::format_to(std::back_inserter(buffer), " {} {} {} {}", v.select1, v.select2,
                               v.blend, v.def);
        }
        if (mask.test(kExpressionFap)) {
            const Expression& e = source.expression;
            if (narrow)
                fmt::format_to(std::back_inserter(buffer), " {}", e.select1);
            else
                fmt::format_to(std::back_inserter(buffer), " {} {} {} {} {} {}", e.select1,
                               e.intensity1, e.select2, e.intensity2, e.init_face, e.def);
        }
        for (int fap = 3; fap <= kFapCount; ++fap)
            if (mask.test(fap)) put_value(source.value(fap));
        buffer += '\n';
        out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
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

    const WriteReport& finish() {
        if (!finished) {
            fill_to(header.frame_count);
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

} // namespace fapgen::fap
