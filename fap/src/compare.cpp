#include "fapgen/fap/compare.hpp"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <exception>
#include <fmt/format.h>
#include <mutex>
#include <thread>

namespace fapgen::fap {
namespace {

// Reads a stream frame by frame, giving the frame at any index (empty where the file skips
// one), for indices that never decrease.
// A reader's frames read on a thread of their own, a batch at a time, and handed over in
// order with the reader's error, if any, where the reader raised it: the same frames and the
// same error at the same call as reading them here. Only for input that cannot block for
// good (a regular file): the thread is joined when this is destroyed.
class ReadAhead {
public:
    explicit ReadAhead(Reader& reader) : reader_(reader), thread_([this] { run(); }) {}
    ~ReadAhead() {
        {
            std::lock_guard lock(mutex_);
            stop_ = true;
        }
        changed_.notify_all();
        thread_.join();
    }
    ReadAhead(const ReadAhead&) = delete;
    ReadAhead& operator=(const ReadAhead&) = delete;

    std::optional<Frame> next() {
        while (taken_ == current_.frames.size()) {
            if (current_.last) {
                if (current_.error) std::rethrow_exception(current_.error);
                return std::nullopt;
            }
            std::unique_lock lock(mutex_);
            changed_.wait(lock, [this] { return !ready_.empty(); });
            current_ = std::move(ready_.front());
            ready_.pop_front();
            taken_ = 0;
            lock.unlock();
            changed_.notify_all();
        }
        return std::move(current_.frames[taken_++]);
    }

private:
    struct Batch {
        std::vector<Frame> frames;
        bool last = false;
        std::exception_ptr error;
    };
    static constexpr std::size_t kBatchFrames = 256, kBatches = 4;

    void run() {
        for (;;) {
            Batch batch;
            try {
                while (batch.frames.size() < kBatchFrames) {
                    std::optional<Frame> frame = reader_.next();
                    if (!frame) {
                        batch.last = true;
                        break;
                    }
                    batch.frames.push_back(std::move(*frame));
                }
            } catch (...) {
                batch.error = std::current_exception();
                batch.last = true;
            }
            const bool last = batch.last;
            std::unique_lock lock(mutex_);
            changed_.wait(lock, [this] { return stop_ || ready_.size() < kBatches; });
            if (stop_) return;
            ready_.push_back(std::move(batch));
            lock.unlock();
            changed_.notify_all();
            if (last) return;
        }
    }

    Reader& reader_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Batch> ready_;
    bool stop_ = false;
    Batch current_;
    std::size_t taken_ = 0;
    std::thread thread_; // last: started once the rest is built
};

class FrameCursor {
public:
    explicit FrameCursor(Reader& reader, ReadAhead* ahead = nullptr)
        : reader_(reader), ahead_(ahead) {
        advance();
    }
    const Frame& at(std::int64_t index) {
        while (pending_ && pending_->index < index)
            advance();
        if (pending_ && pending_->index == index) return *pending_;
        empty_.index = index;
        return empty_;
    }
    void drain() {
        while (pending_)
            advance();
    }
    // Whether the file holds frame `index` (after at(index)).
    bool holds(std::int64_t index) const { return pending_ && pending_->index == index; }
    // The index of the next frame the file holds, at or after the last one asked for.
    std::optional<std::int64_t> upcoming() const {
        return pending_ ? std::optional(pending_->index) : std::nullopt;
    }

private:
    void advance() { pending_ = ahead_ ? ahead_->next() : reader_.next(); }
    Reader& reader_;
    ReadAhead* ahead_;
    std::optional<Frame> pending_;
    Frame empty_;
};

} // namespace

Tolerances Tolerances::uniform(double tolerance) {
    Tolerances t;
    t.by_fap.fill(tolerance);
    return t;
}

double FapDifference::rms() const {
    return compared > 0 ? std::sqrt(sum_squares / static_cast<double>(compared)) : 0.0;
}

std::string_view header_field_key(HeaderField field) {
    switch (field) {
    case HeaderField::version:
        return "version";
    case HeaderField::name:
        return "name";
    case HeaderField::frame_rate:
        return "frame_rate";
    case HeaderField::frame_count:
        return "frame_count";
    }
    return "";
}

void StreamDifference::keep_only(const std::bitset<kFapCount + 1>& kept) {
    for (std::size_t fap = 1; fap < faps.size(); ++fap)
        if (!kept.test(fap)) faps[fap] = FapDifference{};
}

bool StreamDifference::values_differ() const {
    return scaled_beyond() > 0 || std::any_of(faps.begin(), faps.end(),
                                              [](const FapDifference& d) { return d.beyond > 0; });
}

std::int64_t StreamDifference::scaled_beyond() const {
    std::int64_t n = 0;
    for (const FapDifference& d : faps)
        n += d.scaled_beyond;
    return n;
}

std::int64_t StreamDifference::scaled_first_beyond() const {
    std::int64_t first = -1;
    for (const FapDifference& d : faps)
        if (d.scaled_first_beyond >= 0 && (first < 0 || d.scaled_first_beyond < first))
            first = d.scaled_first_beyond;
    return first;
}

double StreamDifference::scaled_max() const {
    double m = 0;
    for (const FapDifference& d : faps)
        m = std::max(m, d.scaled_max);
    return m;
}

bool StreamDifference::masks_differ() const {
    return std::any_of(faps.begin(), faps.end(),
                       [](const FapDifference& d) { return d.mask_differs(); });
}

bool StreamDifference::equal() const {
    return !rate_differs() && !count_differs() && !values_differ() && !masks_differ();
}

std::vector<HeaderDifference> StreamDifference::header_differences() const {
    std::vector<HeaderDifference> out;
    auto add = [&](HeaderField field, std::string x, std::string y, bool counts) {
        if (x != y) out.push_back({field, std::move(x), std::move(y), counts});
    };
    add(HeaderField::version, a.version, b.version, scaled_beyond() > 0);
    add(HeaderField::name, a.name, b.name, false);
    add(HeaderField::frame_rate, fmt::format("{}", a.frame_rate), fmt::format("{}", b.frame_rate),
        true);
    add(HeaderField::frame_count, fmt::format("{}", a.frame_count),
        fmt::format("{}", b.frame_count), true);
    return out;
}

double field_difference(const Frame& a, const Frame& b, int fap) {
    auto d = [](int x, int y) { return std::abs(static_cast<double>(x) - y); };
    if (fap == kVisemeFap) {
        const auto &x = a.viseme, &y = b.viseme;
        return std::max({d(x.select1, y.select1), d(x.select2, y.select2), d(x.blend, y.blend),
                         d(x.def, y.def)});
    }
    if (fap == kExpressionFap) {
        const auto &x = a.expression, &y = b.expression;
        return std::max({d(x.select1, y.select1), d(x.intensity1, y.intensity1),
                         d(x.select2, y.select2), d(x.intensity2, y.intensity2),
                         d(x.init_face, y.init_face), d(x.def, y.def)});
    }
    return std::abs(a.value(fap) - b.value(fap));
}

StreamComparer::StreamComparer(const Header& a, const Header& b, const Tolerances& tolerances,
                               std::optional<Player> shown_by) {
    result_.a = a;
    result_.b = b;
    result_.tolerances = tolerances;
    result_.shown_by = shown_by;
    if (shown_by) {
        scale_a_ = shown_scale(a, *shown_by);
        scale_b_ = shown_scale(b, *shown_by);
        return;
    }
    for (const PlayerInfo& p : player_table()) {
        const double sa = shown_scale(a, p.player), sb = shown_scale(b, p.player);
        if (sa == sb) continue;
        result_.scaled_by.insert(p.player);
        scaled_views_.emplace_back(sa, sb);
    }
}

std::int64_t StreamComparer::positions() const {
    const Header &a = result_.a, &b = result_.b;
    return a.frame_rate == b.frame_rate ? std::max(a.frame_count, b.frame_count) : a.frame_count;
}

std::optional<std::int64_t> StreamComparer::b_index(std::int64_t position) const {
    const Header &a = result_.a, &b = result_.b;
    if (a.frame_rate == b.frame_rate) return position;
    // Latest frame of B at or before A's frame time position / fps_a (small epsilon: the times
    // of both streams are exact multiples of their frame periods).
    const auto j = static_cast<std::int64_t>(
        std::floor(static_cast<double>(position) * b.frame_rate / a.frame_rate + 1e-9));
    if (j >= b.frame_count) return std::nullopt;
    return j;
}

std::int64_t StreamComparer::first_position_showing(std::int64_t b_frame, std::int64_t from) const {
    const Header &a = result_.a, &b = result_.b;
    if (a.frame_rate == b.frame_rate) return std::max(b_frame, from);
    auto shows = [&](std::int64_t position) {
        return static_cast<std::int64_t>(std::floor(
                   static_cast<double>(position) * b.frame_rate / a.frame_rate + 1e-9)) >= b_frame;
    };
    // An estimate from the rates, then corrected to the exact first position b_index() gives.
    auto i = static_cast<std::int64_t>(
        std::ceil(static_cast<double>(b_frame) * a.frame_rate / b.frame_rate));
    i = std::max(i, from);
    while (i > from && shows(i - 1))
        --i;
    while (!shows(i))
        ++i;
    return i;
}

void StreamComparer::compare(std::int64_t position, const Frame& a, const Frame& b) {
    compare(position, a, b, 1);
}

void StreamComparer::compare(std::int64_t position, const Frame& a, const Frame& b,
                             std::int64_t count) {
    result_.frames_compared += count;
    for (int fap = 1; fap <= kFapCount; ++fap) {
        FapDifference& d = result_.faps[static_cast<std::size_t>(fap)];
        const bool on_a = a.mask.test(fap), on_b = b.mask.test(fap);
        if (on_a != on_b) {
            (on_a ? d.mask_only_a : d.mask_only_b) += count;
            if (d.first_mask < 0) d.first_mask = position;
            continue;
        }
        if (!on_a) continue;
        const bool low_level = fap > kExpressionFap;
        for (auto [sa, sb] : scaled_views_) {
            if (!low_level) break;
            const double seen = std::abs(a.value(fap) * sa - b.value(fap) * sb);
            d.scaled_max = std::max(d.scaled_max, seen);
            if (seen > result_.tolerances.of(fap)) {
                ++d.scaled_beyond;
                if (d.scaled_first_beyond < 0) d.scaled_first_beyond = position;
            }
        }
        const double diff = low_level && (scale_a_ != 1 || scale_b_ != 1)
                                ? std::abs(a.value(fap) * scale_a_ - b.value(fap) * scale_b_)
                                : field_difference(a, b, fap);
        d.max = std::max(d.max, diff);
        d.sum_squares += count == 1 ? diff * diff : diff * diff * static_cast<double>(count);
        d.compared += count;
        if (diff > result_.tolerances.of(fap)) {
            d.beyond += count;
            if (d.first_beyond < 0) d.first_beyond = position;
        }
    }
}

StreamDifference compare_streams(Reader& a, Reader& b, const Tolerances& tolerances,
                                 bool read_ahead, std::optional<Player> shown_by) {
    const Header &ha = a.header(), &hb = b.header();
    StreamComparer comparer(ha, hb, tolerances, shown_by);
    std::optional<ReadAhead> ahead;
    if (read_ahead) ahead.emplace(b);
    FrameCursor ca(a), cb(b, ahead ? &*ahead : nullptr);
    const Frame none;
    const std::int64_t positions = comparer.positions();
    const bool same_rate = ha.frame_rate == hb.frame_rate;
    for (std::int64_t i = 0; i < positions;) {
        const std::optional<std::int64_t> j = comparer.b_index(i);
        if (!j) break;
        const Frame& fa = i < ha.frame_count ? ca.at(i) : none;
        const Frame& fb = *j < hb.frame_count ? cb.at(*j) : none;
        // Where A has no frame, the positions up to A's next frame that show the same frame of
        // B (an empty one up to B's next frame, or the same one of B's) compare alike: they are
        // counted at once, so that the work follows the frames the files hold, not the counts
        // their headers announce.
        std::int64_t run = 1;
        if (!(i < ha.frame_count && ca.holds(i))) {
            std::int64_t end = positions;
            if (const auto na = ca.upcoming()) end = std::min(end, *na);
            if (*j < hb.frame_count && cb.holds(*j))
                end = std::min(end, comparer.first_position_showing(*j + 1, i + 1));
            else if (const auto nb = cb.upcoming())
                end = std::min(end, comparer.first_position_showing(*nb, i + 1));
            else if (!same_rate) // where the comparison stops
                end = std::min(end, comparer.first_position_showing(hb.frame_count, i + 1));
            run = std::max<std::int64_t>(end - i, 1);
        }
        comparer.compare(i, fa, fb, run);
        i += run;
    }
    ca.drain(); // a malformed tail is trouble even past the compared range
    cb.drain();
    return comparer.result();
}

} // namespace fapgen::fap
