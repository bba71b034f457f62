// `fapgen calibrate`: the paper's Section 4 applied to a new speaker. A head track (a tracker's
// CSV, a .fap stream's FAP 48, or a video through video_track.hpp) is aligned with the
// speaker's annotated utterance, resampled onto a frame clock and measured PW by PW with
// analyze_head; the statistics per (P,A) give each model point its Amp range and Avg, written
// as a model file that `fapgen synth --model` reads (docs/calibrate.md).
#pragma once

#include "fapgen/synth/analysis.hpp"
#include "fapgen/synth/head_track.hpp"
#include "fapgen/synth/model.hpp"
#include "fapgen/synth/utterance.hpp"

#include <array>
#include <cstddef>
#include <istream>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::synth {

// ------------------------------------------------------------------------------ track files

enum class TrackFormat : std::uint8_t {
    track,    // time,pitch_face_heights: write_track_csv's form (face heights, down positive)
    openface, // OpenFace 2 FeatureExtraction CSV: timestamp, success, pose_Rx (radians)
    degrees,  // time,pitch: seconds and degrees, downward positive
    fap,      // a .fap stream's FAP 48 (head_pitch, AU); frames not animating it are gaps
};

struct TrackFormatInfo {
    TrackFormat format;
    std::string_view key;         // --track-format
    std::string_view description; // for --help and docs
};

std::span<const TrackFormatInfo> track_format_table();
const TrackFormatInfo& track_format_info(TrackFormat format);
std::optional<TrackFormat> find_track_format(std::string_view key);

struct TrackReadOptions {
    std::optional<TrackFormat> format; // sniffed from the first line when not given
    // Angles become face heights as synth turns face heights into head_pitch:
    // face heights = radians × 100,000 / gain (AU per face height).
    double gain_au_per_face_height = 50'000.0;
    bool invert = false; // the track's pitch is upward positive: negate it
    // OpenFace: the face to take; by default the one with the most successful frames (the
    // lowest face_id among equals).
    std::optional<long long> face_id;
};

// The format of a track file from its first line: `time,pitch_face_heights`, `time,pitch`,
// an OpenFace header (cells `timestamp`, `success`, `pose_Rx`, leading spaces allowed), else a
// .fap stream. Throws fapgen::Error (track-format) for a CSV header of none of these.
TrackFormat sniff_track_format(std::string_view first_line, const std::string& file_name);

// Reads a head track in any format. Every problem is a fapgen::Error at the file's line and
// column, with codes:
//   track-empty       the file has no line at all
//   track-format      a CSV header of no known format (--track-format names one)
//   track-column      the header lacks a column the format needs (at the header's end)
//   track-cell        a row has fewer cells than the header needs (at the row's end)
//   track-number      text where a number is expected (at the cell)
//   track-time-order  a time not after the one before (at the cell, naming that line)
//   track-no-samples  no row (or frame) gives a pitch
//   read-error        the stream could not be read
// and the .fap reader's own for a stream.
HeadTrack read_track(std::istream& in, const std::string& file_name,
                     const TrackReadOptions& options, TrackFormat* format_read = nullptr);

// ---------------------------------------------------------------------------- calibration

enum class AmpEstimator : std::uint8_t {
    order, // min − (max − min)/(n − 1), max + (max − min)/(n − 1): a uniform's ends, unbiased
    sd, // mean ± √3·sd: the ends of the uniform with the sample's mean and variance
};

struct AmpEstimatorInfo {
    AmpEstimator estimator;
    std::string_view key;
    std::string_view description;
};
std::span<const AmpEstimatorInfo> amp_estimator_table();
std::optional<AmpEstimator> find_amp_estimator(std::string_view key);

enum class AvgEstimator : std::uint8_t {
    mode,   // the half-sample mode of the PWs' average positions: the value most of them hold
    median, // their median
    mean,   // their mean, as the paper's Table 5 takes Table 3's
};

struct AvgEstimatorInfo {
    AvgEstimator estimator;
    std::string_view key;
    std::string_view description;
};
std::span<const AvgEstimatorInfo> avg_estimator_table();
std::optional<AvgEstimator> find_avg_estimator(std::string_view key);

// The half-sample mode (Bickel and Frühwirth): the shortest interval holding half the values,
// again and again, down to two or three values. nullopt for none.
std::optional<double> half_sample_mode(std::vector<double> values);

struct CalibrationOptions {
    // The timing's time 0 is the track's time `offset` (seconds as ticks).
    Ticks offset = 0;
    // The frame clock the track is resampled onto; 0: the track's rate rounded up.
    int fps = 0;
    // How far the track may fall short of the speech, or run past the timing's end.
    Ticks tolerance = kTicksPerSecond / 2;
    // A model point is calibrated from at least this many measured PWs.
    std::size_t min_words = 10;
    AmpEstimator estimator = AmpEstimator::order;
    AvgEstimator avg_estimator = AvgEstimator::mode;
};

// What calibration found for one model point.
struct PointCalibration {
    std::size_t index = 0; // 0-3: head.point1-4
    double pleasure = 0, arousal = 0;
    std::size_t words = 0;           // PWs of this (P,A) with head frames
    bool calibrated = false;         // words >= min_words: the point takes the values below
    ExpressivityPoint before, after; // the base model's point, and the one written
    // Per PW, Eq. 1 read back (lowest − Avg, the sine's amplitude): observed range and moments.
    double amp_min_seen = 0, amp_max_seen = 0, amp_mean = 0, amp_sd = 0;
    double avg_sd = 0; // spread of the PWs' average positions
};

struct Calibration {
    int fps = 0;               // the frame clock of the measurement
    std::size_t min_words = 0; // the options' minimum of PWs per point
    AmpEstimator estimator = AmpEstimator::order;
    AvgEstimator avg_estimator = AvgEstimator::mode;
    std::size_t frames = 0; // frames of that clock
    std::size_t gap_frames = 0;
    StreamAnalysis analysis; // analyze_head on the resampled track, with the calibrated model
    std::array<PointCalibration, 4> points;
    // (P,A) groups of the annotation at no model point: measured, reported, not used.
    std::vector<ExpressivityGroup> unused_groups;
    ModelSettings settings;        // the base with the calibrated points and the track's gain
    std::vector<Diagnostic> notes; // points kept, groups unused
};

// head_pitch per frame of `clock` (AU, the track's pitch × gain), frame k at track time
// k/fps + offset: the sample there, else linear between the two samples around it when both
// are present and at most two sample periods apart; else a gap (nullopt). Frames from 0 to
// the last sample's time.
std::vector<std::optional<double>> resample_track(const HeadTrack& track, FrameClock clock,
                                                  Ticks offset, double gain_au_per_face_height);

// Aligns, resamples, measures and estimates. `track_name` and `timing_name` name the two
// files in the error (code track-coverage) when one does not cover the other: the track must
// have samples from the first syllable's start to the last one's end, and may not run past
// the timing's end, within `options.tolerance`. Throws fapgen::Error (calibrated-range) when
// an estimate falls outside the range the model file accepts.
Calibration calibrate(const HeadTrack& track, const Utterance& utterance, const ModelSettings& base,
                      const CalibrationOptions& options, const std::string& timing_name);

// The model file of a calibration: TOML that `synth --model` reads, the gain and the four
// points, each with a comment saying what it was measured from (or why it keeps the base's
// values). Deterministic: the same calibration gives the same bytes.
std::string format_calibrated_model(const Calibration& calibration, std::string_view track_name);

} // namespace fapgen::synth
