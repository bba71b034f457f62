// An utterance one PW at a time: the annotation a line at a time and a syllable-level label
// track a segment at a time; other timing read whole first.
#include "fapgen/synth/readings.hpp"
#include "fapgen/synth/timing_input.hpp"
#include "fapgen/synth/utterance.hpp"
#include "load.hpp"
#include "timing/timing_readers.hpp"

#include <algorithm>
#include <cstring>
#include <sstream>
#include <streambuf>

namespace fapgen::synth {
namespace {

// The bytes detection has read, then the rest of the stream, without waiting for more bytes
// than the stream has ready (a pipe fed a line at a time gives each line as it comes).
class PrefixedBuffer final : public std::streambuf {
public:
    PrefixedBuffer(std::string prefix, std::streambuf* rest)
        : prefix_(std::move(prefix)), rest_(rest) {
        setg(prefix_.data(), prefix_.data(), prefix_.data() + prefix_.size());
    }

protected:
    int_type underflow() override {
        if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
        if (!rest_) return traits_type::eof();
        // What the stream has buffered, or one character (which waits for the next bytes).
        std::streamsize n = std::min<std::streamsize>(rest_->in_avail(), sizeof buffer_);
        if (n <= 0) {
            int_type c = rest_->sbumpc();
            if (traits_type::eq_int_type(c, traits_type::eof())) return c;
            buffer_[0] = traits_type::to_char_type(c);
            n = 1;
        } else {
            n = rest_->sgetn(buffer_, n);
        }
        setg(buffer_, buffer_, buffer_ + n);
        return traits_type::to_int_type(*gptr());
    }

private:
    std::string prefix_;
    std::streambuf* rest_;
    char buffer_[1 << 14];
};

} // namespace

struct UtteranceStream::Impl {
    UtteranceInput input;
    const ModelSettings& settings;
    DiagnosticSink notes;
    Utterance start;
    bool incremental = false;
    bool done = false;
    Ticks end = 0;
    // Read whole first.
    std::optional<Utterance> whole;
    std::size_t next_word = 0, next_phone = 0;
    // Read as it comes.
    std::unique_ptr<PrefixedBuffer> timing_buffer;
    std::unique_ptr<std::istream> timing_stream;
    std::unique_ptr<AudacityReader> audacity;
    std::unique_ptr<HtkReader> htk;
    std::string format; // of the timing read a segment at a time
    std::optional<TimingChecker> checker;
    std::unique_ptr<AnnotationReader> annotation;
    std::optional<SyllableClock> clock;
    std::vector<TimedSegment> first_segments; // the first PW's, while it may still need them
    bool recording = false;
    bool reader_failed = false;
    std::size_t words = 0, syllables = 0;
    SourceLocation last_word;
    // The first PW, read at construction so that start() says where its phones come from.
    std::optional<UtterancePiece> first;
    bool has_first = false;

    Impl(const UtteranceInput& in, const ModelSettings& s, const DiagnosticSink& n)
        : input(in), settings(s), notes(n) {}

    void note(const Diagnostic& d) const {
        if (notes) notes(d);
    }
    DiagnosticSink note_sink() const {
        return [this](const Diagnostic& d) { note(d); };
    }

    void read_whole(std::istream& timing, std::optional<std::string> forced_format) {
        UtteranceInput whole_input = input;
        if (input.timing) whole_input.timing = &timing;
        if (forced_format) whole_input.timing_format = std::move(forced_format);
        whole = load_utterance(whole_input, settings, notes);
        start.phone_origin = whole->phone_origin;
    }

    std::optional<TimedSegment> pull() {
        std::optional<TimedSegment> s;
        try {
            s = audacity ? audacity->next() : htk->next();
            if (s) checker->check(*s);
        } catch (const Error&) {
            reader_failed = true; // a malformed timing, not a pairing to try otherwise
            throw;
        }
        if (!s) return s;
        if (recording) first_segments.push_back(*s);
        return s;
    }

    // The first PW's labels are not its syllables: the timing is read whole and grouped, as
    // load_utterance reads it.
    Utterance fall_back(ProsodicWord first_word) {
        Timing timing;
        timing.format = format;
        timing.segments = std::move(first_segments);
        recording = false;
        while (std::optional<TimedSegment> s = pull())
            timing.segments.push_back(std::move(*s));
        timing.level = htk && htk->phone_level() ? SegmentLevel::phone : SegmentLevel::syllable;
        std::vector<ProsodicWord> all_words{std::move(first_word)};
        while (std::optional<ProsodicWord> w = annotation->next()) {
            detail::note_word(*w, input, note_sink());
            all_words.push_back(std::move(*w));
        }
        return detail::utterance_from(std::move(timing), std::move(all_words), input, settings);
    }

    std::optional<UtterancePiece> next_whole() {
        if (next_word == whole->words.size()) {
            done = true;
            end = whole->end;
            return std::nullopt;
        }
        UtterancePiece piece;
        piece.word = whole->words[next_word];
        std::size_t syllable = syllables + piece.word.syllables.size();
        const auto& phones = whole->phones.items();
        while (next_phone < phones.size() && phones[next_phone].value.syllable < syllable)
            piece.phones.push_back(phones[next_phone++]);
        syllables = syllable;
        ++next_word;
        return piece;
    }

    std::optional<UtterancePiece> next_incremental() {
        std::optional<ProsodicWord> word = annotation->next();
        if (!word) {
            if (words == 0)
                throw error_at(annotation->end_location(), "", 1, "no-words",
                               "expected at least one prosodic word ('TEXT P A SYLLABLE...'), "
                               "found none");
            clock->finish(last_word);
            end = clock->end_of_speech();
            detail::check_speech_length(end, last_word);
            done = true;
            return std::nullopt;
        }
        detail::note_word(*word, input, note_sink());
        last_word = word->where;
        UtterancePiece piece;
        if (words == 0 && (audacity || htk)) {
            recording = true;
            ProsodicWord copy = *word;
            try {
                piece.word = clock->place(std::move(*word));
            } catch (const Error&) {
                if (reader_failed) throw;
                whole = fall_back(std::move(copy));
                incremental = false;
                start.phone_origin = whole->phone_origin;
                return next_whole();
            }
            recording = false;
            first_segments = {};
        } else {
            piece.word = clock->place(std::move(*word));
        }
        detail::check_speech_length(piece.word.span().end, last_word);
        piece.phones = romanisation_phones(piece.word, syllables, input.language,
                                           settings.syllable_split, FrameClock{input.fps});
        syllables += piece.word.syllables.size();
        ++words;
        return piece;
    }
};

UtteranceStream::UtteranceStream(const UtteranceInput& input, const ModelSettings& settings,
                                 const DiagnosticSink& notes)
    : impl_(std::make_unique<Impl>(input, settings, notes)) {
    Impl& m = *impl_;
    m.start.language = input.language;
    m.start.phone_origin.format = "romanisation";
    if (!input.annotation) { // the timing carries its own annotation
        m.read_whole(*input.timing, std::nullopt);
        return;
    }
    if (!input.timing) {
        m.annotation = std::make_unique<AnnotationReader>(*input.annotation, input.annotation_name,
                                                          input.language, settings);
        m.clock = SyllableClock::nominal(settings.nominal_syllable);
        m.incremental = true;
        m.first = m.next_incremental();
        m.has_first = true;
        return;
    }
    std::string head;
    std::optional<std::string_view> forced;
    if (input.timing_format) {
        forced = *input.timing_format;
    } else {
        // Detection looks at the first 4 KiB.
        head.resize(kTimingDetectionHead);
        input.timing->read(head.data(), static_cast<std::streamsize>(head.size()));
        head.resize(static_cast<std::size_t>(input.timing->gcount()));
    }
    const TimingFormat& format =
        choose_timing_format(head, input.timing_name, forced, m.note_sink());
    // UTF-16 (a byte-order mark FF FE or FE FF) is converted whole.
    const int first = head.empty() ? input.timing->peek() : static_cast<unsigned char>(head[0]);
    const bool utf16 = first == 0xFF || first == 0xFE;
    m.timing_buffer = std::make_unique<PrefixedBuffer>(std::move(head), input.timing->rdbuf());
    m.timing_stream = std::make_unique<std::istream>(m.timing_buffer.get());
    if (format.key == "audacity")
        m.audacity = std::make_unique<AudacityReader>(*m.timing_stream, input.timing_name);
    else if (format.key == "htk" && !utf16)
        m.htk = std::make_unique<HtkReader>(*m.timing_stream, input.timing_name);
    else {
        m.read_whole(*m.timing_stream, std::string(format.key));
        return;
    }
    m.format = format.key;
    m.checker.emplace(format.unit, input.timing_options);
    m.clock = SyllableClock::from_reader([&m] { return m.pull(); }, input.timing_name);
    m.annotation = std::make_unique<AnnotationReader>(*input.annotation, input.annotation_name,
                                                      input.language, settings);
    m.incremental = true;
    m.first = m.next_incremental();
    m.has_first = true;
}

UtteranceStream::~UtteranceStream() = default;

const Utterance& UtteranceStream::start() const {
    return impl_->start;
}

std::optional<UtterancePiece> UtteranceStream::next() {
    Impl& m = *impl_;
    if (m.has_first) {
        m.has_first = false;
        return std::move(m.first);
    }
    if (m.done) return std::nullopt;
    return m.whole ? m.next_whole() : m.next_incremental();
}

Ticks UtteranceStream::end() const {
    return impl_->end;
}

bool UtteranceStream::incremental() const {
    return impl_->incremental;
}

} // namespace fapgen::synth
