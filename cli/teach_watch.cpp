#include "cli/teach_watch.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <thread>

#include "cli/commands.hpp"

namespace glim::cli {

namespace {

struct FileStamp {
    bool exists = false;
    std::filesystem::file_time_type mtime{};
    std::uintmax_t size = 0;
    friend bool operator==(const FileStamp&, const FileStamp&) = default;
};

FileStamp stamp(const std::string& path) {
    FileStamp s;
    std::error_code ec;
    s.mtime = std::filesystem::last_write_time(path, ec);
    if (ec) return {};
    s.size = std::filesystem::file_size(path, ec);
    if (ec) return {};
    s.exists = true;
    return s;
}

}  // namespace

int run_watch(const Options& o) {
    using namespace std::chrono_literals;
    int status = exit_ok;
    int renders = 0;
    FileStamp last;
    bool reported_missing = false;
    while (true) {
        const FileStamp now = stamp(o.scene_path);
        if (!now.exists) {
            // Editors that save by rename make the file vanish briefly.
            if (!reported_missing) std::fprintf(stderr, "glim: waiting for %s to exist\n", o.scene_path.c_str());
            reported_missing = true;
        } else if (renders == 0 || !(now == last)) {
            reported_missing = false;
            last = now;
            const auto t0 = std::chrono::steady_clock::now();
            status = run_render(o);
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            ++renders;
            if (status == exit_ok)
                std::fprintf(stderr, "glim: rendered %s (%.0f ms); watching %s\n", o.output_path.c_str(), ms,
                             o.scene_path.c_str());
            else
                std::fprintf(stderr, "glim: the render failed (kept the previous image); watching %s\n",
                             o.scene_path.c_str());
            std::fflush(stderr);
            if (o.watch_iterations > 0 && renders >= o.watch_iterations) return status;
        }
        std::this_thread::sleep_for(200ms);
    }
}

}  // namespace glim::cli
