#include "cli/file_io.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace glim::cli {

namespace fs = std::filesystem;

std::optional<std::string> read_text(const std::string& path, std::string& error) {
    if (path == "-") {
        std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
        if (std::cin.bad()) {
            error = "cannot read standard input";
            return std::nullopt;
        }
        return text;
    }
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
        error = "'" + path + "' is a directory";
        return std::nullopt;
    }
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) {
        error = "cannot open '" + path + "': " + std::strerror(errno);
        return std::nullopt;
    }
    std::string text;
    char buf[65536];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
    bool failed = std::ferror(f);
    std::fclose(f);
    if (failed) {
        error = "cannot read '" + path + "'";
        return std::nullopt;
    }
    return text;
}

bool write_atomically(const std::string& path, const std::vector<unsigned char>& bytes,
                      const std::string& input_path, std::string& error) {
    std::error_code ec;
    if (input_path != "-" && fs::exists(path, ec) && fs::equivalent(path, input_path, ec)) {
        error = "the output '" + path + "' is the scene itself; refusing to overwrite it";
        return false;
    }
    fs::path target(path);
    fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::string tmpl = (dir / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
    std::vector<char> name(tmpl.begin(), tmpl.end());
    name.push_back('\0');
    int fd = ::mkstemp(name.data());
    if (fd < 0) {
        error = "cannot create a file in '" + dir.string() + "': " + std::strerror(errno);
        return false;
    }
    auto fail = [&](const std::string& what) {
        error = what + " '" + path + "': " + std::strerror(errno);
        ::close(fd);
        ::unlink(name.data());
        return false;
    };
    const unsigned char* p = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        ssize_t w = ::write(fd, p, left);
        if (w < 0) {
            if (errno == EINTR) continue;
            return fail("cannot write");
        }
        p += w;
        left -= static_cast<std::size_t>(w);
    }
    // No fsync: the contract is that a failed run never leaves a partial
    // file or clobbers the old image, which write errors plus the rename
    // give (ext4 reserves blocks at write(), so a full disk fails there).
    // Durability across a power cut is not asked for, and an fsync can cost
    // more than rendering a small scene.
    // mkstemp creates 0600; an image is an ordinary user file.
    mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    if (::close(fd) != 0) {
        error = "cannot write '" + path + "': " + std::strerror(errno);
        ::unlink(name.data());
        return false;
    }
    if (std::rename(name.data(), path.c_str()) != 0) {
        error = "cannot write '" + path + "': " + std::strerror(errno);
        ::unlink(name.data());
        return false;
    }
    return true;
}

}  // namespace glim::cli
