// Writes a test video of a real face that moves by a known head track: a portrait photograph,
// moved vertically over a still background by FAP 48 of a .fap stream (head_pitch / gain face
// heights, downward positive, times the face height rendered), with a little noise, as MJPG
// in an AVI.
//
//   make_face_video --portrait JPG --cascade XML -o OUT.avi (--fap STREAM | --frames N --no-face)
//                   [--gain AU] [--face-height PX] [--size WxH] [--fps N] [--noise SIGMA]
//                   [--seed N] [--second-face] [--lead-in N]
//
// The face height in pixels is the cascade's box height on the portrait, scaled: the tool
// measures the portrait's face once with the cascade and scales it so that its box is
// --face-height pixels high (default 80), and prints both. --second-face adds a smaller
// (0.6 times), mirrored, still copy of the face on the right; --no-face writes the background
// alone; --lead-in N starts the video with N frames of the head at rest (pitch 0) before the
// stream's first frame, as a recording that starts before the speech. Same arguments, same
// frames.
#include "fapgen/fap/reader.hpp"

#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct Options {
    std::string portrait, cascade, fap, output;
    double gain = 50000, face_height = 80, noise = 2, fps = 25;
    int width = 320, height = 240, frames = 0, lead_in = 0;
    unsigned seed = 1;
    bool second_face = false, no_face = false;
};

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
            return argv[++i];
        };
        if (a == "--portrait")
            o.portrait = value();
        else if (a == "--cascade")
            o.cascade = value();
        else if (a == "--fap")
            o.fap = value();
        else if (a == "-o")
            o.output = value();
        else if (a == "--gain")
            o.gain = std::stod(value());
        else if (a == "--face-height")
            o.face_height = std::stod(value());
        else if (a == "--noise")
            o.noise = std::stod(value());
        else if (a == "--fps")
            o.fps = std::stod(value());
        else if (a == "--frames")
            o.frames = std::stoi(value());
        else if (a == "--lead-in")
            o.lead_in = std::stoi(value());
        else if (a == "--seed")
            o.seed = static_cast<unsigned>(std::stoul(value()));
        else if (a == "--second-face")
            o.second_face = true;
        else if (a == "--no-face")
            o.no_face = true;
        else if (a == "--size") {
            const std::string s = value();
            const auto x = s.find('x');
            if (x == std::string::npos) throw std::runtime_error("--size: expected WxH");
            o.width = std::stoi(s.substr(0, x));
            o.height = std::stoi(s.substr(x + 1));
        } else
            throw std::runtime_error("unknown argument " + a);
    }
    if (o.portrait.empty() || o.cascade.empty() || o.output.empty())
        throw std::runtime_error("expected --portrait, --cascade and -o");
    if (o.fap.empty() == (o.frames == 0))
        throw std::runtime_error("expected one of --fap STREAM and --frames N");
    return o;
}

// Head pitch per frame in face heights (FAP 48 / gain), and the stream's frame rate.
std::vector<double> read_pitch(const Options& o, double& fps) {
    std::ifstream in(o.fap, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open " + o.fap);
    fapgen::fap::Reader reader(in, o.fap);
    fps = reader.header().frame_rate;
    std::vector<double> pitch;
    double last = 0;
    while (auto frame = reader.next()) {
        if (frame->mask.test(48)) last = frame->value(48) / o.gain;
        pitch.push_back(last);
    }
    return pitch;
}

// The portrait's face box, by the cascade the measurement uses.
cv::Rect portrait_face(const cv::Mat& portrait, const std::string& cascade_path) {
    cv::CascadeClassifier cascade;
    if (!cascade.load(cascade_path)) throw std::runtime_error("cannot load " + cascade_path);
    cv::Mat gray;
    cv::cvtColor(portrait, gray, cv::COLOR_BGR2GRAY);
    cv::equalizeHist(gray, gray);
    std::vector<cv::Rect> faces;
    cascade.detectMultiScale(gray, faces, 1.05, 3, 0, {gray.cols / 8, gray.cols / 8});
    if (faces.empty()) throw std::runtime_error("no face found in the portrait");
    return *std::max_element(faces.begin(), faces.end(),
                             [](cv::Rect a, cv::Rect b) { return a.area() < b.area(); });
}

// The head and shoulders around `face` of the portrait scaled so that the face is `height`
// pixels high; `face_in_sprite` is the face box in the result.
cv::Mat sprite(const cv::Mat& portrait, cv::Rect face, double height, bool mirror,
               cv::Rect2d& face_in_sprite) {
    const double scale = height / face.height;
    cv::Mat scaled;
    cv::resize(portrait, scaled, {}, scale, scale, cv::INTER_AREA);
    const cv::Rect2d f(face.x * scale, face.y * scale, face.width * scale, face.height * scale);
    const cv::Rect crop =
        cv::Rect(static_cast<int>(f.x - 0.45 * f.width), static_cast<int>(f.y - 0.45 * f.height),
                 static_cast<int>(1.9 * f.width), static_cast<int>(2.3 * f.height)) &
        cv::Rect(0, 0, scaled.cols, scaled.rows);
    cv::Mat out = scaled(crop).clone();
    face_in_sprite = cv::Rect2d(f.x - crop.x, f.y - crop.y, f.width, f.height);
    if (mirror) {
        cv::flip(out, out, 1);
        face_in_sprite.x = out.cols - face_in_sprite.x - face_in_sprite.width;
    }
    out.convertTo(out, CV_32FC3);
    return out;
}

// `image` moved by (dx, dy) (bicubic, sub-pixel) over `frame`.
void paste(cv::Mat& frame, const cv::Mat& image, double dx, double dy) {
    const cv::Matx23d shift(1, 0, dx, 0, 1, dy);
    cv::Mat moved, alpha;
    cv::warpAffine(image, moved, shift, frame.size(), cv::INTER_CUBIC, cv::BORDER_CONSTANT);
    cv::Mat ones(image.size(), CV_32FC1, cv::Scalar(1));
    cv::warpAffine(ones, alpha, shift, frame.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    cv::Mat alpha3;
    cv::merge(std::vector<cv::Mat>{alpha, alpha, alpha}, alpha3);
    frame = frame.mul(cv::Scalar(1, 1, 1) - alpha3) + moved.mul(alpha3);
}

// A still background: a soft gradient with blurred texture, seeded.
cv::Mat background(int width, int height, unsigned seed) {
    cv::Mat bg(height, width, CV_32FC3);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            bg.at<cv::Vec3f>(y, x) = cv::Vec3f(
                90.0f + 60.0f * static_cast<float>(x) / static_cast<float>(width),
                110.0f + 40.0f * static_cast<float>(y) / static_cast<float>(height), 120.0f);
    cv::Mat texture(height, width, CV_32FC3);
    cv::RNG rng(seed);
    rng.fill(texture, cv::RNG::NORMAL, 0, 25);
    cv::GaussianBlur(texture, texture, {0, 0}, 3);
    return bg + texture;
}

int run(const Options& o) {
    double fps = o.fps;
    std::vector<double> pitch = o.fap.empty()
                                    ? std::vector<double>(static_cast<std::size_t>(o.frames), 0.0)
                                    : read_pitch(o, fps);
    pitch.insert(pitch.begin(), static_cast<std::size_t>(std::max(0, o.lead_in)), 0.0);
    const cv::Mat portrait = cv::imread(o.portrait, cv::IMREAD_COLOR);
    if (portrait.empty()) throw std::runtime_error("cannot read " + o.portrait);
    const cv::Rect face = portrait_face(portrait, o.cascade);

    cv::Mat still = background(o.width, o.height, o.seed);
    cv::Rect2d speaker_face, other_face;
    const cv::Mat speaker = sprite(portrait, face, o.face_height, false, speaker_face);
    // The speaker's face centred at (0.5 or 0.35 of the width, 0.42 of the height) at pitch 0.
    const double cx = (o.second_face ? 0.35 : 0.5) * o.width, cy = 0.42 * o.height;
    const double x0 = cx - (speaker_face.x + speaker_face.width / 2);
    const double y0 = cy - (speaker_face.y + speaker_face.height / 2);
    if (o.second_face) {
        const cv::Mat other = sprite(portrait, face, 0.6 * o.face_height, true, other_face);
        paste(still, other, 0.8 * o.width - (other_face.x + other_face.width / 2),
              0.4 * o.height - (other_face.y + other_face.height / 2));
    }
    fmt::print("portrait face box {}x{} px at ({}, {}); rendering a face height of {} px, {} "
               "frames at {} fps{}{}\n",
               face.width, face.height, face.x, face.y, o.face_height, pitch.size(), fps,
               o.second_face ? ", with a second face" : "", o.no_face ? ", no face" : "");

    const std::string partial = o.output + ".part.avi";
    cv::VideoWriter writer(partial, cv::CAP_OPENCV_MJPEG,
                           cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, {o.width, o.height});
    if (!writer.isOpened()) throw std::runtime_error("cannot write " + partial);
    cv::Mat frame, noise(o.height, o.width, CV_32FC3), out;
    cv::RNG rng(o.seed + 1);
    for (double p : pitch) {
        frame = still.clone();
        if (!o.no_face) paste(frame, speaker, x0, y0 + p * o.face_height);
        if (o.noise > 0) {
            rng.fill(noise, cv::RNG::NORMAL, 0, o.noise);
            frame += noise;
        }
        frame.convertTo(out, CV_8UC3); // saturating
        writer.write(out);
    }
    writer.release();
    std::filesystem::rename(partial, o.output);
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(parse(argc, argv));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "make_face_video: %s\n", e.what());
        return 2;
    }
}
