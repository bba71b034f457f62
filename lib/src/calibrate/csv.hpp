// The CSV rows of the track readers (lib/src/calibrate/): cells with their columns, numbers
// and times read from them, and the located errors every reader raises the same way.
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/synth/head_track.hpp"

#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::synth::csv {

struct Cell {
    std::string_view text;  // without the spaces around it
    std::size_t column = 0; // 1-based byte column of its first character (or where it would be)
};

// Splits a line at its commas; each cell trimmed of spaces and tabs.
std::vector<Cell> split(std::string_view line);

// Reads the lines of one CSV file, counting them, for the readers' messages.
class Lines {
public:
    Lines(std::istream& in, std::string file_name) : in_(in), file_(std::move(file_name)) {}
    // The next line that is not blank; false at the end (throws read-error when reading fails).
    bool next();
    const std::string& line() const { return line_; }
    // Continues after a line read elsewhere (the header, read to sniff the format).
    void skip_to(std::size_t number, std::string line) {
        number_ = number;
        line_ = std::move(line);
    }
    std::size_t number() const { return number_; }
    const std::string& file() const { return file_; }
    // An error at `column` of the current line.
    Error error(std::size_t column, std::size_t span, std::string code, std::string message) const;
    // The cell `index` of `cells`, or a track-cell error at the line's end naming `header`.
    const Cell& cell(const std::vector<Cell>& cells, std::size_t index,
                     std::string_view header) const;
    // A signed decimal ("-0.25", "12", "1e-3"); a track-number error naming `what` otherwise.
    double number(const Cell& cell, std::string_view what) const;
    // Seconds as a signed decimal, exactly to the tick.
    Ticks seconds(const Cell& cell) const;

private:
    std::istream& in_;
    std::string file_;
    std::string line_;
    std::size_t number_ = 0;
};

// The header's column named `name` (exact match), or a track-column error at the header line.
std::size_t require_column(const Lines& lines, const std::vector<Cell>& header,
                           std::string_view name, std::string_view format);

// Appends a sample, checking that its time comes after the last one (track-time-order at the
// time's cell, naming the line of the one before).
void append_sample(const Lines& lines, const Cell& time_cell, HeadTrack& track,
                   std::vector<std::size_t>& sample_lines, TrackSample sample);

// The nominal rate of a track: one over the median interval between its samples (0 for fewer
// than two).
double median_rate(const HeadTrack& track);

// A track-no-samples error at `where` (the file's last line) when no sample has a pitch.
void require_samples(const HeadTrack& track, std::string_view what, SourceLocation where,
                     std::string source_line = {});

} // namespace fapgen::synth::csv
