// measure_video: loads the video module (the OpenCV part, opencv_measure.cpp) on first use and
// calls it, so that linking the video component adds no library to a program's start.
#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/synth/video_track.hpp"

#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>
#include <fmt/format.h>
#include <mutex>
#include <string>
#include <vector>

namespace fapgen::synth {

namespace {

using Entry = int (*)(const std::string*, const VideoOptions*, HeadTrack*, Diagnostic*);

// The module: $FAPGEN_VIDEO_MODULE when set, else the installed one, else the build tree's.
Entry load(const std::string& video, std::string& tried) {
    std::vector<std::string> candidates;
    if (const char* env = std::getenv("FAPGEN_VIDEO_MODULE"); env && *env)
        candidates.emplace_back(env);
    else
        candidates = {FAPGEN_VIDEO_MODULE_INSTALLED, FAPGEN_VIDEO_MODULE_BUILT};
    for (const std::string& path : candidates) {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) {
            tried += fmt::format("{}{}: not found", tried.empty() ? "" : "; ", path);
            continue;
        }
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            tried += fmt::format("{}{}", tried.empty() ? "" : "; ", dlerror());
            continue;
        }
        if (void* entry = dlsym(handle, "fapgen_video_measure_v1"))
            return reinterpret_cast<Entry>(entry);
        tried += fmt::format("{}{}: no fapgen_video_measure_v1", tried.empty() ? "" : "; ", path);
        dlclose(handle);
    }
    (void)video;
    return nullptr;
}

} // namespace

HeadTrack measure_video(const std::string& path, const VideoOptions& options) {
    static std::once_flag once;
    static Entry entry = nullptr;
    static std::string tried;
    std::call_once(once, [&] { entry = load(path, tried); });
    if (!entry)
        throw error_at(
            {path, 0, 0}, "", 1, "read-error",
            fmt::format("cannot read videos: the video module cannot be loaded ({})", tried));
    HeadTrack track;
    Diagnostic error;
    if (entry(&path, &options, &track, &error) != 0) throw Error(std::move(error));
    return track;
}

} // namespace fapgen::synth
