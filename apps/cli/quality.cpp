// SPDX-License-Identifier: MIT
// `strata quality`: measure, write the tables, then draw the figures with the plotting script that
// ships beside the binary (python3-matplotlib).
#include "arguments.hpp"
#include "commands.hpp"
#include "common/json_text.hpp"
#include "common/staged_file.hpp"
#include "progress.hpp"
#include "quality/report.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits.h>
#include <spawn.h>
#include <stdexcept>

extern char** environ;

namespace strata::cli {

namespace {

/// The directory of the running executable.
std::string executable_directory() {
    char path[PATH_MAX];
    const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
    if (n <= 0) return ".";
    path[n] = '\0';
    std::string p(path);
    const auto slash = p.find_last_of('/');
    return slash == std::string::npos ? "." : p.substr(0, slash);
}

/// plot_quality.py: beside the binary (build tree) or in ../share/strata (installed).
std::string find_plot_script() {
    const std::string dir = executable_directory();
    for (const std::string& candidate :
         {dir + "/plot_quality.py", dir + "/../share/strata/plot_quality.py"})
        if (access(candidate.c_str(), R_OK) == 0) return candidate;
    return "";
}

/// Run python3 on the script; the exit status, or -1 when python3 could not start.  Debian's
/// /usr/bin/python3 comes first: python3-matplotlib installs for it, whatever else is on PATH.
int run_plot_script(const std::string& script, const std::string& out_dir) {
    const std::string python =
        access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
    std::vector<std::string> words{python, script, out_dir};
    std::vector<char*> argv;
    for (std::string& w : words)
        argv.push_back(w.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return -1;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace

quality_job parse_quality(const std::vector<std::string>& words) {
    const arguments args(words, {"--out", "--pixels", "--max-spp", "--seed", "--no-plots"},
                         {"--no-plots"});
    quality_job job;
    job.out = args.required("--out");
    job.options.film_side = static_cast<uint32_t>(
        parse_unsigned("--pixels", args.value("--pixels").value_or("16"), 1, 256));
    const auto max_spp =
        parse_unsigned("--max-spp", args.value("--max-spp").value_or("4096"), 1, 65536);
    if ((max_spp & (max_spp - 1)) != 0)
        throw usage_error("--max-spp must be a power of two in [1, 65536], got " +
                          std::to_string(max_spp));
    job.options.seed = parse_unsigned("--seed", args.value("--seed").value_or("1"), 0, UINT64_MAX);
    job.options.spps.clear();
    for (uint64_t spp = 1; spp <= max_spp; spp *= 4)
        job.options.spps.push_back(static_cast<uint32_t>(spp));
    if (job.options.spps.back() != max_spp)
        job.options.spps.push_back(static_cast<uint32_t>(max_spp));
    job.plots = !args.flag("--no-plots");
    return job;
}

int run_quality(const quality_job& job) {
    const std::string& out = job.out;
    quality::quality_options options = job.options;
    // Refuse an unusable destination before the measurements, not after.
    std::error_code error;
    // Appended rather than "'" + ...: g++ 12 warns falsely there (-Wrestrict, GCC PR 105329).
    const std::string shown = std::string(1, '\'').append(apps::clip_for_message(out)).append("'");
    if (std::filesystem::exists(out, error) && !std::filesystem::is_directory(out, error))
        throw usage_error("--out must name a writable directory, got " + shown);
    std::filesystem::create_directories(out, error); // like mkdir -p
    if (error)
        throw std::runtime_error("cannot create the --out directory " + shown + ": " +
                                 error.message());
    struct stat st {};
    if (stat(out.c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || access(out.c_str(), W_OK) != 0)
        throw usage_error("--out must name a writable directory, got " + shown);
    const std::string script = job.plots ? find_plot_script() : "";
    if (job.plots && script.empty())
        throw std::runtime_error("plot_quality.py was not found beside the strata binary; "
                                 "reinstall, or pass --no-plots for the tables only");
    // Staged now: an unwritable directory fails here, before minutes of measuring.
    apps::staged_file csv(out + "/quality.csv"), patterns(out + "/patterns.csv"),
        errors(out + "/error_images.csv"), markdown(out + "/quality.md");

    progress_meter meter("quality", "steps");
    options.progress = [&](double fraction) {
        meter.update(static_cast<uint64_t>(fraction * 1000), 1000);
    };
    const quality::quality_report report = quality::run_quality(options);
    for (auto [file, text] : {std::pair{&csv, quality::render_csv(report)},
                              std::pair{&patterns, quality::render_patterns_csv(report)},
                              std::pair{&errors, quality::render_error_images_csv(report)},
                              std::pair{&markdown, quality::render_markdown(report)}})
        file->write(text.data(), text.size());
    apps::publish({&csv, &patterns, &errors, &markdown});
    std::cerr << "strata: wrote " << out
              << "/quality.md, quality.csv, patterns.csv and error_images.csv (" << report.seconds
              << " s)\n";
    if (!job.plots) return 0;
    const int status = run_plot_script(script, out);
    if (status != 0) {
        std::cerr << "strata: error: the figures were not drawn (" << script << " exited with "
                  << status << "); it needs python3 and python3-matplotlib "
                  << "(apt-get install python3-matplotlib). The tables are written.\n";
        return 1;
    }
    return 0;
}

} // namespace strata::cli
