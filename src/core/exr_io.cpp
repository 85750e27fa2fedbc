// OpenEXR output (libopenexr): float images that compositing and 3D tools read as they are,
// beside the .npy NumPy reads. Written through write_atomically like every output file, by an
// Imf::OStream over the temporary file.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfOutputFile.h>
#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>

#include "core/atomic_file.h"
#include "tessera/error.h"
#include "tessera/output_files.h"

namespace tessera {

namespace {

class FileStream final : public Imf::OStream {
  public:
    FileStream(std::FILE* f, const std::string& name) : Imf::OStream(name.c_str()), f_(f) {}

    void write(const char c[], int n) override {
        if (std::fwrite(c, 1, static_cast<std::size_t>(n), f_) != static_cast<std::size_t>(n))
            throw std::runtime_error(std::strerror(errno));
    }
    std::uint64_t tellp() override { return static_cast<std::uint64_t>(ftello(f_)); }
    void seekp(std::uint64_t pos) override {
        if (fseeko(f_, static_cast<off_t>(pos), SEEK_SET) != 0)
            throw std::runtime_error(std::strerror(errno));
    }

  private:
    std::FILE* f_;
};

}  // namespace

void write_exr(const std::string& path, int width, int height,
               const std::vector<std::string>& channels, const float* samples) {
    if (width <= 0 || height <= 0 || channels.empty())
        throw Error(fmt::format("{}: an OpenEXR image needs a non-empty image and a channel",
                                path.empty() ? "''" : path));
    write_atomically(path, "OpenEXR", [&](std::FILE* f) -> std::string {
        try {
            Imf::Header header(width, height);
            header.compression() = Imf::ZIP_COMPRESSION;  // lossless; the values are data
            const std::size_t n = channels.size();
            const std::size_t pixel = n * sizeof(float);
            Imf::FrameBuffer frame;
            for (std::size_t c = 0; c < n; ++c) {
                header.channels().insert(channels[c], Imf::Channel(Imf::FLOAT));
                // The slices point into the caller's interleaved samples; OpenEXR only reads.
                char* base = const_cast<char*>(reinterpret_cast<const char*>(samples + c));
                frame.insert(channels[c], Imf::Slice(Imf::FLOAT, base, pixel,
                                                     pixel * static_cast<std::size_t>(width)));
            }
            FileStream stream(f, path);
            Imf::OutputFile file(stream, header);
            file.setFrameBuffer(frame);
            file.writePixels(height);
        } catch (const std::exception& e) {
            return e.what();
        }
        return "";
    });
}

}  // namespace tessera
