// PNG and EXR through libpng and OpenEXR (core/png_codec, core/exr_codec):
// what they write decodes, in OpenImageIO, to exactly what OpenImageIO's own
// writer stored before; what they read from OpenImageIO's files is bit for
// bit what OpenImageIO read; a header declaring too many pixels is refused
// before anything is allocated; other formats go through the plugin.
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include "core/error.hpp"
#include "core/image.hpp"
#include "core/image_io.hpp"
#include "core/input_file.hpp"
#include "run_whitted.hpp"
#include "temp_dir.hpp"
#include "test_files.hpp"

namespace {

namespace fs = std::filesystem;
using whitted::Image;
using whitted::test::TempDir;

// Every float a render can produce, and the awkward ones: all 8-bit steps,
// the rounding midpoints, out of range, negative zero, NaN, infinities.
Image awkward_image() {
    std::vector<float> v;
    for (int i = 0; i <= 255; ++i) {
        v.push_back(static_cast<float>(i) / 255.0f);
        v.push_back((static_cast<float>(i) + 0.5f) / 255.0f);
    }
    for (float f : {-1.0f, -0.0f, 1e-30f, 1.0000001f, 7.25f, 1e30f, std::numeric_limits<float>::quiet_NaN(),
                    std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                    std::numeric_limits<float>::denorm_min()})
        v.push_back(f);
    Image img(37, 5);  // 555 channels: odd width, rows not a multiple of anything
    for (std::size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = v[i % v.size()] * (i % 7 == 3 ? 0.999f : 1.0f);
    return img;
}

struct OiioPixels {
    int width = 0, height = 0, channels = 0;
    std::vector<float> f;
    std::vector<std::uint8_t> u8;
};

OiioPixels oiio_read(const fs::path& path) {
    OiioPixels p;
    auto in = OIIO::ImageInput::open(path.string());
    EXPECT_TRUE(in) << path << ": " << OIIO::geterror();
    if (!in) return p;
    const OIIO::ImageSpec& spec = in->spec();
    p.width = spec.width;
    p.height = spec.height;
    p.channels = spec.nchannels;
    const std::size_t n = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) * static_cast<std::size_t>(spec.nchannels);
    p.f.resize(n);
    EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, p.f.data())) << in->geterror();
    if (spec.format == OIIO::TypeDesc::UINT8) {
        p.u8.resize(n);
        EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, p.u8.data())) << in->geterror();
    }
    return p;
}

void oiio_write(const fs::path& path, int w, int h, int nc, OIIO::TypeDesc type, const void* data,
                const std::string& compression = "") {
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out) << OIIO::geterror();
    OIIO::ImageSpec spec(w, h, nc, type);
    if (!compression.empty()) spec.attribute("compression", compression);
    ASSERT_TRUE(out->open(path.string(), spec) && out->write_image(type, data) && out->close()) << out->geterror();
}

// The old writer, for comparison: OpenImageIO's PNG of to_8bit and EXR with "zip".
void oiio_write_image(const Image& img, const fs::path& path) {
    if (path.extension() == ".png") {
        std::vector<std::uint8_t> bytes(img.rgb.size());
        for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = whitted::to_8bit(img.rgb[i]);
        oiio_write(path, img.width, img.height, 3, OIIO::TypeDesc::UINT8, bytes.data());
    } else {
        oiio_write(path, img.width, img.height, 3, OIIO::TypeDesc::FLOAT, img.rgb.data(), "zip");
    }
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(ImageIo, PngDecodesInOpenImageIoToTheSameBytesAsItsOwnWriterStored) {
    whitted::Inputs inputs;
    TempDir dir;
    const Image img = awkward_image();
    whitted::write_image(img, dir / "new.png", inputs);
    oiio_write_image(img, dir / "old.png");
    const OiioPixels now = oiio_read(dir / "new.png"), before = oiio_read(dir / "old.png");
    ASSERT_EQ(now.width, 37);
    ASSERT_EQ(now.height, 5);
    ASSERT_EQ(now.channels, 3);
    ASSERT_FALSE(now.u8.empty());
    EXPECT_EQ(now.u8, before.u8);
    for (std::size_t i = 0; i < img.rgb.size(); ++i) ASSERT_EQ(now.u8[i], whitted::to_8bit(img.rgb[i])) << i;
    EXPECT_TRUE(same_bits(now.f, before.f));
}

TEST(ImageIo, ExrDecodesInOpenImageIoToTheSameFloatBits) {
    whitted::Inputs inputs;
    TempDir dir;
    const Image img = awkward_image();
    whitted::write_image(img, dir / "new.exr", inputs);
    const OiioPixels now = oiio_read(dir / "new.exr");
    ASSERT_EQ(now.width, 37);
    ASSERT_EQ(now.height, 5);
    ASSERT_EQ(now.channels, 3);
    EXPECT_TRUE(same_bits(now.f, img.rgb));  // NaN, infinities and -0 included
    auto in = OIIO::ImageInput::open((dir / "new.exr").string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(in->spec().get_string_attribute("compression"), "zip");
}

TEST(ImageIo, ReadsWhatItWritesAndWhatOpenImageIoWroteAsOpenImageIoReadIt) {
    whitted::Inputs inputs;
    TempDir dir;
    const Image img = awkward_image();
    for (const char* ext : {".png", ".exr"}) {
        oiio_write_image(img, dir / (std::string("old") + ext));
        whitted::write_image(img, dir / (std::string("new") + ext), inputs);
        const OiioPixels reference = oiio_read(dir / (std::string("old") + ext));
        for (const char* name : {"old", "new"}) {
            const Image back = whitted::read_image(dir / (std::string(name) + ext), inputs);
            EXPECT_EQ(back.width, 37);
            EXPECT_EQ(back.height, 5);
            EXPECT_TRUE(same_bits(back.rgb, reference.f)) << name << ext;
        }
    }
}

TEST(ImageIo, ReadsOtherPngLayoutsAsOpenImageIoDid) {
    whitted::Inputs inputs;
    TempDir dir;
    // Every 16-bit value once, as grey; every 8-bit value in grey and RGB.
    std::vector<std::uint16_t> g16(256 * 256);
    for (std::size_t i = 0; i < g16.size(); ++i) g16[i] = static_cast<std::uint16_t>(i * 40503u);  // a permutation
    oiio_write(dir / "g16.png", 256, 256, 1, OIIO::TypeDesc::UINT16, g16.data());
    std::vector<std::uint16_t> rgb16(64 * 3 * 7);
    for (std::size_t i = 0; i < rgb16.size(); ++i) rgb16[i] = static_cast<std::uint16_t>(i * 977u);
    oiio_write(dir / "rgb16.png", 64, 7, 3, OIIO::TypeDesc::UINT16, rgb16.data());
    std::vector<std::uint8_t> g8(256);
    for (std::size_t i = 0; i < 256; ++i) g8[i] = static_cast<std::uint8_t>(i);
    oiio_write(dir / "g8.png", 16, 16, 1, OIIO::TypeDesc::UINT8, g8.data());
    for (const char* name : {"g16.png", "rgb16.png", "g8.png"}) {
        const OiioPixels ref = oiio_read(dir / name);
        const Image img = whitted::read_image(dir / name, inputs);
        ASSERT_EQ(img.width, ref.width) << name;
        ASSERT_EQ(img.height, ref.height) << name;
        const auto nc = static_cast<std::size_t>(ref.channels);
        std::vector<float> expect(img.rgb.size());
        for (std::size_t p = 0; p < expect.size() / 3; ++p)
            for (std::size_t c = 0; c < 3; ++c) expect[p * 3 + c] = ref.f[p * nc + (nc >= 3 ? c : 0)];
        EXPECT_TRUE(same_bits(img.rgb, expect)) << name;
    }
}

TEST(ImageIo, ReadsHalfTiledAndOffsetExrAsOpenImageIoDid) {
    whitted::Inputs inputs;
    TempDir dir;
    std::vector<float> px(19 * 11 * 4);
    for (std::size_t i = 0; i < px.size(); ++i) px[i] = std::sin(static_cast<float>(i)) * 40.0f;
    {
        // half, tiled, RGBA, a data window that does not start at 0.
        auto out = OIIO::ImageOutput::create((dir / "tiled.exr").string());
        OIIO::ImageSpec spec(19, 11, 4, OIIO::TypeDesc::HALF);
        spec.x = -3;
        spec.y = 5;
        spec.tile_width = spec.tile_height = 8;
        spec.attribute("compression", "piz");
        ASSERT_TRUE(out->open((dir / "tiled.exr").string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, px.data()) &&
                    out->close())
            << out->geterror();
    }
    oiio_write(dir / "y.exr", 19, 11, 1, OIIO::TypeDesc::FLOAT, px.data(), "none");
    for (const char* name : {"tiled.exr", "y.exr"}) {
        const OiioPixels ref = oiio_read(dir / name);
        const Image img = whitted::read_image(dir / name, inputs);
        ASSERT_EQ(img.width, 19) << name;
        ASSERT_EQ(img.height, 11) << name;
        const auto nc = static_cast<std::size_t>(ref.channels);
        std::vector<float> expect(img.rgb.size());
        for (std::size_t p = 0; p < expect.size() / 3; ++p)
            for (std::size_t c = 0; c < 3; ++c) expect[p * 3 + c] = ref.f[p * nc + (nc >= 3 ? c : 0)];
        EXPECT_TRUE(same_bits(img.rgb, expect)) << name;
    }
}

// The file's IHDR (PNG) or dataWindow (EXR) rewritten to declare w x h.
std::string declaring(std::string bytes, const std::string& ext, std::uint32_t w, std::uint32_t h) {
    if (ext == ".png") {
        // signature (8), length (4), "IHDR", width, height (big-endian), ..., CRC over type and data.
        for (int i = 0; i < 4; ++i) {
            bytes[static_cast<std::size_t>(16 + i)] = static_cast<char>(w >> (24 - 8 * i));
            bytes[static_cast<std::size_t>(20 + i)] = static_cast<char>(h >> (24 - 8 * i));
        }
        const uLong crc = crc32(0, reinterpret_cast<const Bytef*>(bytes.data() + 12), 17);
        for (int i = 0; i < 4; ++i) bytes[static_cast<std::size_t>(29 + i)] = static_cast<char>(crc >> (24 - 8 * i));
        return bytes;
    }
    // "dataWindow\0box2i\0", size 16, then xMin, yMin, xMax, yMax (little-endian).
    const std::string key("dataWindow\0box2i\0", 17);
    const auto at = bytes.find(key);
    if (at == std::string::npos) {
        ADD_FAILURE() << "no dataWindow";
        return bytes;
    }
    const std::size_t box = at + key.size() + 4;
    const std::uint32_t v[4] = {0, 0, w - 1, h - 1};
    for (int k = 0; k < 4; ++k)
        for (int i = 0; i < 4; ++i) bytes[box + static_cast<std::size_t>(4 * k + i)] = static_cast<char>(v[k] >> (8 * i));
    return bytes;
}

TEST(ImageIo, HeadersDeclaringMoreThanTheLimitAreRefusedNamingFileSizeAndLimit) {
    whitted::Inputs inputs;
    static_assert(whitted::kMaxImageFilePixels == 67108864u, "docs/scene-format.md states the limit");
    TempDir dir;
    for (const char* ext : {".png", ".exr"}) {
        whitted::write_image(Image(4, 3), dir / (std::string("small") + ext), inputs);
        const std::string small = whitted::test::read_file(dir / (std::string("small") + ext));
        // Just over the limit (8193 x 8192) and absurd (a million on a side): both refused from the header alone.
        for (const auto& [w, h] : {std::pair<std::uint32_t, std::uint32_t>{8193, 8192}, {1000000u, 1000000u}}) {
            const fs::path file = dir.write(std::string("big") + std::to_string(w) + ext, declaring(small, ext, w, h));
            try {
                whitted::read_image(file, inputs);
                ADD_FAILURE() << file << " was read";
            } catch (const whitted::InputError& e) {
                const std::string msg = e.what();
                EXPECT_EQ(msg, file.string() + ": the image declares " + std::to_string(w) + " x " + std::to_string(h) +
                                   " pixels, more than the 67108864 that whitted reads (kMaxImageFilePixels); use a "
                                   "smaller image");
            }
        }
        // A header under the limit passes; the missing pixels are then the error.
        const fs::path edge = dir.write(std::string("edge") + ext, declaring(small, ext, 64, 48));
        try {
            whitted::read_image(edge, inputs);
            ADD_FAILURE() << edge << " was read";
        } catch (const whitted::InputError& e) {
            EXPECT_EQ(std::string(e.what()).find("declares"), std::string::npos) << e.what();
            EXPECT_EQ(std::string(e.what()).rfind(edge.string() + ": ", 0), 0u) << e.what();
        }
    }
    // The boundary itself: 8192 x 8192 is the limit exactly.
    EXPECT_NO_THROW(whitted::check_declared_size("f", 8192, 8192));
    EXPECT_NO_THROW(whitted::check_declared_size("f", 67108864, 1));
    EXPECT_THROW(whitted::check_declared_size("f", 8192, 8193), whitted::InputError);
    EXPECT_THROW(whitted::check_declared_size("f", 67108865, 1), whitted::InputError);
    EXPECT_THROW(whitted::check_declared_size("f", std::uint64_t{1} << 32, std::uint64_t{1} << 32), whitted::InputError);
}

TEST(ImageIo, TruncatedAndMislabelledFilesAreInputErrorsOnOneLine) {
    whitted::Inputs inputs;
    TempDir dir;
    whitted::write_image(awkward_image(), dir / "a.png", inputs);
    whitted::write_image(awkward_image(), dir / "a.exr", inputs);
    for (const char* ext : {".png", ".exr"}) {
        const std::string whole = whitted::test::read_file(dir / (std::string("a") + ext));
        const fs::path cut = dir.write(std::string("cut") + ext, whole.substr(0, whole.size() / 2));
        const fs::path text = dir.write(std::string("text") + ext, "not an image\n");
        for (const fs::path& f : {cut, text}) {
            try {
                whitted::read_image(f, inputs);
                ADD_FAILURE() << f << " was read";
            } catch (const whitted::InputError& e) {
                const std::string msg = e.what();
                EXPECT_EQ(msg.rfind(f.string() + ": cannot ", 0), 0u) << msg;
                EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
            }
        }
    }
}

TEST(ImageIo, OtherFormatsAreReadThroughThePlugin) {
    whitted::Inputs inputs;
    TempDir dir;
    std::vector<float> px(9 * 4 * 3);
    for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<float>(i) * 0.25f;
    oiio_write(dir / "p.hdr", 9, 4, 3, OIIO::TypeDesc::FLOAT, px.data());
    std::vector<std::uint8_t> b(9 * 4 * 3);
    for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<std::uint8_t>(i * 7);
    oiio_write(dir / "p.tif", 9, 4, 3, OIIO::TypeDesc::UINT8, b.data());
    for (const char* name : {"p.hdr", "p.tif"}) {
        const OiioPixels ref = oiio_read(dir / name);
        const Image img = whitted::read_image(dir / name, inputs);
        EXPECT_EQ(img.width, 9);
        EXPECT_EQ(img.height, 4);
        EXPECT_TRUE(same_bits(img.rgb, ref.f)) << name;
    }
}

// Without the plugin beside it (a copy of whitted alone in a directory),
// a .hdr is an environment error naming the file, the format, where it
// looked and the fix; PNG and EXR still work, since they never need it.
TEST(ImageIo, WithoutThePluginOtherFormatsNameTheFormatAndTheFix) {
    whitted::Inputs inputs;
    TempDir dir;
    fs::create_directories(dir / "bin");
    const fs::path exe = dir / "bin" / "whitted";
    fs::copy_file(WHITTED_BINARY, exe);
    std::vector<float> px(4 * 3, 0.5f);
    oiio_write(dir / "a.hdr", 2, 2, 3, OIIO::TypeDesc::FLOAT, px.data());
    const whitted::test::Result r =
        whitted::test::run_shell(whitted::test::quote(exe.string()) + " compare " + whitted::test::quote((dir / "a.hdr").string()) +
                                 " " + whitted::test::quote((dir / "a.hdr").string()));
    EXPECT_EQ(r.status, 3) << r.err;
    const std::string lib = (dir / "lib" / "libwhitted_oiio.so").string();
    EXPECT_EQ(r.err, "whitted: reading " + (dir / "a.hdr").string() +
                         " (a .hdr file) needs whitted's OpenImageIO plugin libwhitted_oiio.so, which cannot be loaded: " + lib +
                         " (missing), " + (dir / "bin" / "libwhitted_oiio.so").string() +
                         " (missing); build it (cmake --build build --target whitted_oiio) or install OpenImageIO (Debian: "
                         "libopenimageio-dev), or use a .png or .exr file\n");
    // The same copy with the plugin in ../lib reads it.
    fs::create_directories(dir / "lib");
    fs::copy_file(fs::path(WHITTED_BINARY).parent_path().parent_path() / "lib" / "libwhitted_oiio.so", lib);
    const whitted::test::Result ok =
        whitted::test::run_shell(whitted::test::quote(exe.string()) + " compare " + whitted::test::quote((dir / "a.hdr").string()) +
                                 " " + whitted::test::quote((dir / "a.hdr").string()));
    EXPECT_EQ(ok.status, 0) << ok.err;
    // PNG and EXR need no plugin.
    fs::remove(lib);
    whitted::write_image(Image(3, 2), dir / "a.png", inputs);
    whitted::write_image(Image(3, 2), dir / "a.exr", inputs);
    for (const char* f : {"a.png", "a.exr"}) {
        const whitted::test::Result r2 = whitted::test::run_shell(whitted::test::quote(exe.string()) + " compare " +
                                                                  whitted::test::quote((dir / f).string()) + " " +
                                                                  whitted::test::quote((dir / f).string()));
        EXPECT_EQ(r2.status, 0) << f << ": " << r2.err;
    }
}

}  // namespace
