// fapgen batch: the utterances of a manifest, each exactly a `fapgen synth`, on several threads,
// and a shard of them for a scheduler that spreads a corpus over machines (docs/batch.md).
#include "command.hpp"
#include "fapgen/fap/text_input.hpp"
#include "fapgen/synth/batch.hpp"
#include "input.hpp"
#include "options.hpp"
#include "progress.hpp"
#include "synth_job.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <fmt/format.h>
#include <mutex>
#include <sstream>
#include <system_error>
#include <thread>

namespace fapgen::cli {
namespace {

using namespace fapgen::synth;

// Manifest errors shown before the rest are only counted.
constexpr std::size_t kShownManifestErrors = 20;

SynthJob job_of(const ManifestEntry& e) {
    SynthJob job;
    job.input.pw_path = e.annotation;
    job.input.timing_path = e.timing;
    job.input.timing_format = e.timing_format.value_or("auto");
    job.input.tier = e.tier;
    job.input.lang = std::string(language_info(e.language).key);
    job.input.model_path = e.model;
    job.input.verbose = e.verbose;
    job.language = e.language;
    job.output = e.output;
    job.stream_name = e.name;
    job.fps = e.fps;
    job.seed = e.seed;
    job.layers = e.layers;
    job.strict = e.strict;
    job.quiet = true; // the batch draws its own line
    return job;
}

// What a job leaves to print: its warnings and notes, and its error when it failed.
struct JobReport {
    std::string text;
    bool failed = false;
};

JobReport run_job(const SynthJob& job) {
    JobReport r;
    auto add = [&](const std::string& line) { r.text += line + "\n"; };
    try {
        // Notes (the timing format detected, the readings chosen) only for lines that ask
        // for them with verbose=true: a corpus would print one for every line.
        synthesize(job, [&](const Diagnostic& d) {
            if (d.severity != Severity::note || job.input.verbose) add(render(d));
        });
    } catch (const Error& e) {
        add(render(e.diagnostic()));
        r.failed = true;
    } catch (const std::exception& e) { // a file that cannot be opened or written
        add(fmt::format("error: {}", e.what()));
        r.failed = true;
    } catch (...) {
        add("error: unknown failure");
        r.failed = true;
    }
    return r;
}

int run_batch_command(const std::vector<std::string>& args) {
    CommandLine cl{
        "batch", "fapgen batch MANIFEST [-j N] [--shard K/N] [--quiet]",
        "Synthesises the utterances a manifest lists, one a line: ANNOTATION TIMING OUTPUT "
        "[KEY=VALUE ...], where '-' as TIMING means nominal durations and the keys are synth's "
        "options (seed, lang, model, fps, timing-format, tier, name, strict, verbose, living, "
        "and one per layer: head, lips, blink, brows, gaze, idle, expression); relative paths are "
        "relative to the manifest's folder (docs/batch.md). Each "
        "line gives the bytes `fapgen synth` gives with the same options. The whole manifest is "
        "checked first: an error in it is reported at MANIFEST:LINE:COL and nothing is run (exit "
        "2). Each job's warnings and error are printed when it ends, after the manifest line "
        "that asked for it; a job that fails writes nothing, the others are kept, and the exit "
        "status is 1. --shard K/N runs utterance lines K, K+N, K+2N, ... only, for a job array "
        "or GNU parallel."};
    std::string manifest_path, shard_text;
    int threads = 0;
    bool quiet = false;
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    cl.options.add_options()("manifest", po::value(&manifest_path),
                             "the manifest ('-' is standard input)")(
        "jobs,j", po::value(&threads),
        fmt::format("utterances synthesised at once (default: the cores, {} here)", cores).c_str())(
        "shard", po::value(&shard_text),
        "K/N: only utterance lines K, K+N, K+2N, ... (1 <= K <= N)")(
        "quiet,q", po::bool_switch(&quiet), "no progress line");
    cl.positional.add("manifest", 1);
    po::variables_map vm;
    if (auto exit = parse_command_line(cl, args, vm)) return *exit;
    if (manifest_path.empty()) {
        print_usage_error(cl.command, "expected a MANIFEST");
        return kExitTrouble;
    }
    if (vm.count("jobs") && threads < 1) {
        print_usage_error(cl.command, fmt::format("--jobs: expected 1 or more, found {}", threads));
        return kExitTrouble;
    }
    if (!vm.count("jobs")) threads = static_cast<int>(cores);
    Shard shard;
    if (vm.count("shard")) {
        auto s = parse_shard(shard_text);
        if (!s) {
            print_usage_error(cl.command,
                              fmt::format("--shard: expected K/N, whole numbers with 1 <= K <= "
                                          "N, found '{}'",
                                          shard_text));
            return kExitTrouble;
        }
        shard = *s;
    }

    InputFile input(manifest_path); // std::runtime_error naming it: exit 2 in main()
    const std::string folder =
        manifest_path == "-" ? "" : std::filesystem::path(manifest_path).parent_path().string();
    std::string text;
    try {
        text = fap::read_whole_text(input.stream(), input.display_name());
    } catch (const Error& e) {
        fmt::print(stderr, "{}\n", e.diagnostic());
        return kExitTrouble;
    }
    const Manifest manifest = parse_manifest(text, input.display_name(), folder);
    if (!manifest.errors.empty()) {
        for (std::size_t i = 0; i < manifest.errors.size() && i < kShownManifestErrors; ++i)
            fmt::print(stderr, "{}\n", manifest.errors[i]);
        if (manifest.errors.size() > kShownManifestErrors)
            fmt::print(stderr, "... and {} more errors\n",
                       manifest.errors.size() - kShownManifestErrors);
        fmt::print(stderr, "fapgen batch: {}: {} {} in the manifest; nothing was run\n",
                   input.display_name(), manifest.errors.size(),
                   manifest.errors.size() == 1 ? "error" : "errors");
        return kExitTrouble;
    }

    std::vector<const ManifestEntry*> entries;
    for (const ManifestEntry& e : manifest.entries)
        if (shard.contains(e.ordinal)) entries.push_back(&e);
    std::vector<SynthJob> jobs;
    jobs.reserve(entries.size());
    for (const ManifestEntry* e : entries)
        jobs.push_back(job_of(*e));

    // Workers take the jobs in manifest order; each report is printed by this thread once its
    // job has ended, whole, so that no two jobs' messages mix.
    std::vector<JobReport> reports(jobs.size());
    std::atomic<std::size_t> next{0};
    std::mutex mutex;
    std::condition_variable ended;
    std::deque<std::size_t> finished;
    auto work = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < jobs.size();) {
            JobReport report = run_job(jobs[i]);
            {
                std::lock_guard lock(mutex);
                reports[i] = std::move(report);
                finished.push_back(i);
            }
            ended.notify_one();
        }
    };
    Progress progress(input.display_name(), jobs.size(), ProgressUnit::utterances, quiet);
    std::vector<std::thread> workers;
    struct Join {
        std::vector<std::thread>& threads;
        ~Join() {
            for (std::thread& t : threads)
                if (t.joinable()) t.join();
        }
    } join{workers};
    const std::size_t wanted =
        std::min<std::size_t>(static_cast<std::size_t>(threads), jobs.size());
    for (std::size_t t = 0; t < wanted; ++t) {
        try {
            workers.emplace_back(work);
        } catch (const std::system_error&) { // no more threads to be had: run on those there are
            if (workers.empty()) throw;
            break;
        }
    }

    std::size_t done = 0, failed = 0;
    while (done < jobs.size()) {
        std::deque<std::size_t> now;
        {
            std::unique_lock lock(mutex);
            ended.wait(lock, [&] { return !finished.empty(); });
            now.swap(finished);
        }
        for (std::size_t i : now) {
            JobReport& r = reports[i];
            if (!r.text.empty()) {
                progress.clear();
                fmt::print(stderr, "{}:{}: in this job:\n{}", entries[i]->where.file,
                           entries[i]->where.line, r.text);
            }
            if (r.failed) ++failed;
            ++done;
            progress.advance(1);
        }
    }
    progress.finish();

    std::string summary =
        fmt::format("{} {}: {} written, {} failed", jobs.size(),
                    jobs.size() == 1 ? "utterance" : "utterances", jobs.size() - failed, failed);
    if (shard.count > 1)
        summary +=
            fmt::format(" (shard {}/{} of {})", shard.index, shard.count, manifest.utterance_lines);
    fmt::print(stderr, "{}\n", summary);
    for (std::size_t i = 0; i < jobs.size(); ++i)
        if (reports[i].failed)
            fmt::print(stderr, "  failed: {}:{}: {}\n", entries[i]->where.file,
                       entries[i]->where.line, entries[i]->source_line);
    return failed == 0 ? kExitOk : kExitFailed;
}

} // namespace

int run_batch(const std::vector<std::string>& args) {
    return run_batch_command(args);
}

} // namespace fapgen::cli
