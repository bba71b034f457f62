#include "fapgen/fap/statistics.hpp"

#include <algorithm>

namespace fapgen::fap {

void ValueStatistics::add(double value) {
    if (frames == 0) min = max = value;
    min = std::min(min, value);
    max = std::max(max, value);
    sum += value;
    ++frames;
}

double ValueStatistics::mean() const {
    return frames > 0 ? sum / static_cast<double>(frames) : 0.0;
}

void FapStatistics::add(const Frame& frame) {
    ++frames_;
    for (int fap = 1; fap <= kFapCount; ++fap) {
        if (!frame.mask.test(fap)) continue;
        ValueStatistics& s = faps_[static_cast<std::size_t>(fap)];
        if (fap == kVisemeFap)
            s.add(frame.viseme.select1);
        else if (fap == kExpressionFap)
            s.add(frame.expression.select1);
        else
            s.add(frame.value(fap));
    }
}

std::size_t FapStatistics::animated() const {
    return static_cast<std::size_t>(std::count_if(
        faps_.begin(), faps_.end(), [](const ValueStatistics& s) { return s.frames > 0; }));
}

FapStatistics read_statistics(Reader& reader) {
    FapStatistics statistics;
    while (auto frame = reader.next())
        statistics.add(*frame);
    return statistics;
}

} // namespace fapgen::fap
