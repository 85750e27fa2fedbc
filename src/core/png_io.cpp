// PNG output (encoded by png_encode.cpp), written safely: the image goes to a new file with a
// unique name in the target's folder (created with O_EXCL, so no planted file or link is ever
// written through), is flushed to disk and only then renamed over the target, so a reader sees the
// old image or the whole new one. Only regular files are replaced (docs/scene-format.md, "Output").
#include <fcntl.h>
#include <fmt/format.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/png_encode.h"
#include "tessera/error.h"
#include "tessera/output_files.h"
#include "tessera/renderer.h"

namespace tessera {
namespace {

// One PNG into `f`; "" or why not.
std::string write_png_file(std::FILE* f, int width, int height, int bit_depth, int channels,
                           const std::uint8_t* pixels, std::size_t bytes_per_row) {
    std::vector<std::uint8_t> png;
    try {
        png = encode_png(width, height, bit_depth, channels, pixels,
                         static_cast<std::ptrdiff_t>(bytes_per_row));
    } catch (const std::bad_alloc&) {
        return "out of memory";
    }
    return std::fwrite(png.data(), 1, png.size(), f) == png.size() ? "" : std::strerror(errno);
}

// The temporary files being written, for the signal handler to remove: fixed slots of plain
// characters, since a handler may only read memory and call async-signal-safe functions.
// A slot is claimed before its file is created (kCreating), with the signals held back in the
// creating thread, and marked kReady once the name is final. A process-directed signal may land
// on any other thread meanwhile (a pool worker); that thread hands it to the creating one, where
// it waits until the file is known, instead of dying with the file left behind.
constexpr std::size_t kSlots = 16, kPathMax = 4096;
enum SlotState : int { kFree, kClaimed, kCreating, kReady };
struct Slot {
    std::atomic<int> state{kFree};
    pthread_t owner{};
    char path[kPathMax];
};
std::array<Slot, kSlots> g_slots;

// Claims a slot for a temporary file while it exists; a path too long or every slot busy is
// simply not cleaned up on a signal (it still is on every error).
class TemporaryFile {
  public:
    TemporaryFile() {
        for (Slot& s : g_slots) {
            int expected = kFree;
            if (s.state.compare_exchange_strong(expected, kClaimed)) {
                s.owner = pthread_self();  // read by the handler only once kCreating
                s.state.store(kCreating);
                slot_ = &s;
                return;
            }
        }
    }
    ~TemporaryFile() {
        if (slot_) slot_->state.store(kFree);
    }
    // The file's final name, from the moment it exists.
    void created(const std::string& path) {
        if (!slot_) return;
        if (path.size() >= kPathMax) {
            slot_->state.store(kFree);
            slot_ = nullptr;
            return;
        }
        std::memcpy(slot_->path, path.c_str(), path.size() + 1);
        slot_->state.store(kReady);
    }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;

  private:
    Slot* slot_ = nullptr;
};

extern "C" void remove_temporaries_and_die(int sig) {
    bool handed_on = false;
    for (Slot& s : g_slots)
        if (s.state.load() == kCreating && !pthread_equal(s.owner, pthread_self())) {
            pthread_kill(s.owner, sig);
            handed_on = true;
        }
    if (handed_on) return;
    for (Slot& s : g_slots)
        if (s.state.load() == kReady) unlink(s.path);
    std::signal(sig, SIG_DFL);
    raise(sig);
}

// What is at `path` now: nothing, a regular file (replaced), or something tessera refuses to
// replace. Returns "" or why not.
std::string refuse_target(const std::string& path) {
    struct stat st {};
    if (lstat(path.c_str(), &st) != 0) return errno == ENOENT ? "" : std::strerror(errno);
    if (S_ISREG(st.st_mode)) return "";
    if (S_ISDIR(st.st_mode)) return "is a directory";
    if (S_ISLNK(st.st_mode))
        return "is a symbolic link (tessera replaces only regular files; name the file it points "
               "to)";
    return "is not a regular file (a device, pipe or socket): tessera writes images only to "
           "regular files";
}

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE};

// Holds the signals above back while the temporary file is created and registered, so that no
// signal finds it created but not yet known to the handler.
class SignalsHeld {
  public:
    SignalsHeld() {
        sigset_t set;
        sigemptyset(&set);
        for (const int sig : kSignals) sigaddset(&set, sig);
        pthread_sigmask(SIG_BLOCK, &set, &old_);
    }
    ~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
    SignalsHeld(const SignalsHeld&) = delete;
    SignalsHeld& operator=(const SignalsHeld&) = delete;

  private:
    sigset_t old_;
};

}  // namespace

void remove_partial_output_on_signals() {
    for (const int sig : kSignals) {
        struct sigaction old {};
        if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        struct sigaction sa {};
        sa.sa_handler = remove_temporaries_and_die;
        sigemptyset(&sa.sa_mask);
        sigaction(sig, &sa, nullptr);
    }
}

void write_atomically(const std::string& path, const std::string& what,
                      const std::function<std::string(std::FILE*)>& write) {
    const auto fail = [&](const std::string& why) {
        return Error(fmt::format("{}: cannot write {}: {}", path.empty() ? "''" : path, what, why));
    };
    if (path.empty()) throw fail("the output path is empty");
    if (const std::string why = refuse_target(path); !why.empty()) throw fail(why);

    // A hidden, unique name beside the target, so that the rename stays within one file system.
    namespace fs = std::filesystem;
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string tmp = (dir / fmt::format(".{}.tmp-XXXXXX", target.filename().string())).string();
    std::vector<char> name(tmp.begin(), tmp.end());
    name.push_back('\0');
    std::optional<SignalsHeld> held(std::in_place);
    TemporaryFile cleanup;
    const int fd = mkostemp(name.data(), O_CLOEXEC);  // O_CREAT | O_EXCL: never an existing file
    if (fd < 0) throw fail(std::strerror(errno));
    tmp.assign(name.data());
    cleanup.created(tmp);
    held.reset();
    // mkstemp makes the file 0600; an image is as readable as any file the user creates.
    const mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);

    std::string failure;
    std::FILE* f = fdopen(fd, "wb");
    if (!f) {
        failure = std::strerror(errno);
        close(fd);
    } else {
        failure = write(f);
        // Flushed and on disk before the rename, so that a crash after it cannot leave an
        // empty or partial file under the target's name.
        if (failure.empty() && (std::fflush(f) != 0 || fsync(fileno(f)) != 0))
            failure = std::strerror(errno);
        if (std::fclose(f) != 0 && failure.empty()) failure = std::strerror(errno);
    }
    if (failure.empty() && std::rename(tmp.c_str(), path.c_str()) != 0)
        failure = std::strerror(errno);
    if (!failure.empty()) {
        unlink(tmp.c_str());
        throw fail(failure);
    }
    // The rename itself on disk too.
    if (const int d = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); d >= 0) {
        fsync(d);
        close(d);
    }
}

void write_text_file(const std::string& path, const std::string& text) {
    write_atomically(path, "file", [&](std::FILE* f) -> std::string {
        return std::fwrite(text.data(), 1, text.size(), f) == text.size() ? ""
                                                                          : std::strerror(errno);
    });
}

void write_png(const FrameBuffer& fb, const std::string& path) {
    if (path.empty()) throw Error("'': cannot write PNG: the output path is empty");
    if (fb.width <= 0 || fb.height <= 0 ||
        fb.rgba.size() != static_cast<std::size_t>(fb.width) * fb.height * 4)
        throw Error(fmt::format("{}: frame buffer is empty or inconsistent", path));
    write_atomically(path, "PNG", [&](std::FILE* f) {
        return write_png_file(f, fb.width, fb.height, 8, 4, fb.rgba.data(),
                              static_cast<std::size_t>(fb.width) * 4);
    });
}

void write_png16(const std::string& path, int width, int height, int channels,
                 const std::uint16_t* samples) {
    if (width <= 0 || height <= 0 || (channels != 1 && channels != 3))
        throw Error(fmt::format("{}: a 16-bit PNG needs a non-empty image of 1 or 3 channels",
                                path.empty() ? "''" : path));
    write_atomically(path, "PNG", [&](std::FILE* f) {
        return write_png_file(f, width, height, 16, channels,
                              reinterpret_cast<const std::uint8_t*>(samples),
                              static_cast<std::size_t>(width) * channels * 2);
    });
}

}  // namespace tessera
