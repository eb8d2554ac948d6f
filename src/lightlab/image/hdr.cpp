#include "lightlab/image/hdr.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <fmt/format.h>

#include "lightlab/image/output_file.h"
#include "lightlab/image/posix_file.h"

namespace lightlab {

HdrImage::HdrImage(int width, int height, glm::vec3 fill) : width_(width), height_(height) {
  for (const auto& [name, v] : {std::pair{"width", width}, std::pair{"height", height}}) {
    if (v < 1 || v > Image::kMaxSize) {
      throw std::invalid_argument(
          fmt::format("HdrImage: {} {} is outside [1, {}]", name, v, Image::kMaxSize));
    }
  }
  pixels_.assign(std::size_t(width) * std::size_t(height), fill);
}

std::string_view toneTransferName(ToneTransfer transfer) {
  return transfer == ToneTransfer::Srgb ? "srgb" : "linear";
}

std::optional<ToneTransfer> toneTransferFromName(std::string_view name) {
  if (name == "linear") return ToneTransfer::Linear;
  if (name == "srgb") return ToneTransfer::Srgb;
  return std::nullopt;
}

unsigned char toneMapValue(float v, const ToneMap& toneMap) {
  float x = v * toneMap.exposure;
  if (!(x > 0.0f)) return 0;  // NaN and negatives
  if (x >= 1.0f) return 255;
  if (toneMap.transfer == ToneTransfer::Srgb) {
    x = x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
  }
  return static_cast<unsigned char>(std::lround(std::clamp(x, 0.0f, 1.0f) * 255.0f));
}

Image toneMap(const HdrImage& image, const ToneMap& toneMap) {
  Image out(image.width(), image.height(), {0, 0, 0, 255});
  const std::span<const glm::vec3> in = image.pixels();
  const std::span<glm::u8vec4> px = out.pixels();
  for (std::size_t i = 0; i < in.size(); ++i) {
    px[i] = {toneMapValue(in[i].r, toneMap), toneMapValue(in[i].g, toneMap),
             toneMapValue(in[i].b, toneMap), 255};
  }
  return out;
}

void toneMapInPlace(Image& image, const ToneMap& toneMap) {
  if (toneMap.identity()) return;
  unsigned char lut[256];
  for (int b = 0; b < 256; ++b) lut[b] = toneMapValue(float(b) / 255.0f, toneMap);
  for (glm::u8vec4& p : image.pixels()) p = {lut[p.r], lut[p.g], lut[p.b], p.a};
}

std::optional<HdrFormat> hdrFormatFor(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".pfm") return HdrFormat::Pfm;
  if (ext == ".exr") return HdrFormat::Exr;
  return std::nullopt;
}

std::string_view hdrExtensions() {
  return ".pfm, .exr";
}

namespace {

// OpenEXR's output into memory, so that the file is written by writeFileAtomically.
class MemoryOStream final : public Imf::OStream {
 public:
  MemoryOStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    const std::size_t end = pos_ + std::size_t(n);
    if (end > bytes_.size()) bytes_.resize(end);
    std::memcpy(bytes_.data() + pos_, c, std::size_t(n));
    pos_ = end;
  }
  uint64_t tellp() override { return pos_; }
  void seekp(uint64_t pos) override { pos_ = std::size_t(pos); }
  std::vector<unsigned char> take() { return std::move(bytes_); }

 private:
  std::vector<unsigned char> bytes_;
  std::size_t pos_ = 0;
};

std::vector<unsigned char> encodeExr(const HdrImage& image) {
  Imf::Header header(image.width(), image.height());
  header.compression() = Imf::ZIP_COMPRESSION;
  for (const char* c : {"R", "G", "B"}) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
  MemoryOStream stream;
  Imf::OutputFile file(stream, header);
  Imf::FrameBuffer fb;
  // glm::vec3 is three packed floats, rows top-down: EXR's own order (y grows down).
  char* base = const_cast<char*>(reinterpret_cast<const char*>(image.pixels().data()));
  const std::size_t xs = sizeof(glm::vec3), ys = xs * std::size_t(image.width());
  fb.insert("R", Imf::Slice(Imf::FLOAT, base, xs, ys));
  fb.insert("G", Imf::Slice(Imf::FLOAT, base + sizeof(float), xs, ys));
  fb.insert("B", Imf::Slice(Imf::FLOAT, base + 2 * sizeof(float), xs, ys));
  file.setFrameBuffer(fb);
  file.writePixels(image.height());
  return stream.take();
}

std::vector<unsigned char> encodePfm(const HdrImage& image) {
  const std::string head = fmt::format("PF\n{} {}\n-1.0\n", image.width(), image.height());
  std::vector<unsigned char> out(head.begin(), head.end());
  static_assert(std::endian::native == std::endian::little, "PFM is written little-endian");
  // PFM's rows go bottom-up.
  for (int y = image.height() - 1; y >= 0; --y) {
    const auto* row = reinterpret_cast<const unsigned char*>(&image.at(0, y));
    out.insert(out.end(), row, row + sizeof(glm::vec3) * std::size_t(image.width()));
  }
  return out;
}

[[noreturn]] void badFile(const std::filesystem::path& path, const std::string& why) {
  throw std::runtime_error(fmt::format("readHdrImage: '{}': {}", path.string(), why));
}

HdrImage readPfm(const std::filesystem::path& path, const std::string& bytes) {
  // "PF" or "Pf", whitespace, width, height, scale (negative: little-endian), one whitespace byte.
  std::size_t pos = 0;
  auto token = [&]() {
    while (pos < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
    const std::size_t start = pos;
    while (pos < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
    return bytes.substr(start, pos - start);
  };
  const std::string magic = token();
  if (magic != "PF" && magic != "Pf") badFile(path, "not a PFM file (it must start with PF or Pf)");
  const int channels = magic == "PF" ? 3 : 1;
  long long size[2] = {0, 0};
  double scale = 0.0;
  try {
    for (long long& s : size) {
      const std::string t = token();
      std::size_t used = 0;
      s = std::stoll(t, &used);
      if (used != t.size()) throw std::invalid_argument(t);
    }
    const std::string t = token();
    std::size_t used = 0;
    scale = std::stod(t, &used);
    if (used != t.size()) throw std::invalid_argument(t);
  } catch (const std::exception&) {
    badFile(path, "its header is not 'PF width height scale'");
  }
  for (long long s : size) {
    if (s < 1 || s > Image::kMaxSize) {
      badFile(path,
              fmt::format("size {}×{} is outside [1, {}]", size[0], size[1], Image::kMaxSize));
    }
  }
  if (scale == 0.0 || !std::isfinite(scale)) badFile(path, "its scale is 0 or not finite");
  ++pos;  // the one whitespace byte before the data
  const int w = int(size[0]), h = int(size[1]);
  const std::size_t need = std::size_t(w) * std::size_t(h) * std::size_t(channels) * 4;
  if (pos > bytes.size() || bytes.size() - pos < need) {
    badFile(path, fmt::format("it holds {} bytes of pixels where {}×{} needs {}",
                              pos > bytes.size() ? 0 : bytes.size() - pos, w, h, need));
  }
  const bool swap = (scale < 0.0) != (std::endian::native == std::endian::little);
  HdrImage image(w, h);
  const char* p = bytes.data() + pos;
  for (int y = h - 1; y >= 0; --y) {
    for (int x = 0; x < w; ++x) {
      float v[3];
      for (int c = 0; c < channels; ++c) {
        unsigned char b[4];
        std::memcpy(b, p, 4);
        p += 4;
        if (swap) std::reverse(b, b + 4);
        std::memcpy(&v[c], b, 4);
      }
      image.at(x, y) = channels == 3 ? glm::vec3(v[0], v[1], v[2]) : glm::vec3(v[0]);
    }
  }
  return image;
}

HdrImage readExr(const std::filesystem::path& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i dw = file.header().dataWindow();
    const long long w = static_cast<long long>(dw.max.x) - dw.min.x + 1;
    const long long h = static_cast<long long>(dw.max.y) - dw.min.y + 1;
    if (w < 1 || h < 1 || w > Image::kMaxSize || h > Image::kMaxSize) {
      badFile(path, fmt::format("size {}×{} is outside [1, {}]", w, h, Image::kMaxSize));
    }
    HdrImage image{static_cast<int>(w), static_cast<int>(h)};
    const std::size_t xs = sizeof(glm::vec3), ys = xs * std::size_t(w);
    // The slices' base addresses are those of pixel (0, 0) of the data window's coordinates.
    char* base = reinterpret_cast<char*>(image.pixels().data()) -
                 std::ptrdiff_t(dw.min.x) * std::ptrdiff_t(xs) -
                 std::ptrdiff_t(dw.min.y) * std::ptrdiff_t(ys);
    Imf::FrameBuffer fb;
    fb.insert("R", Imf::Slice(Imf::FLOAT, base, xs, ys, 1, 1, 0.0));
    fb.insert("G", Imf::Slice(Imf::FLOAT, base + sizeof(float), xs, ys, 1, 1, 0.0));
    fb.insert("B", Imf::Slice(Imf::FLOAT, base + 2 * sizeof(float), xs, ys, 1, 1, 0.0));
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    return image;
  } catch (const std::runtime_error& e) {
    if (std::string_view(e.what()).starts_with("readHdrImage:")) throw;
    badFile(path, e.what());
  } catch (const std::exception& e) {
    badFile(path, e.what());
  }
}

}  // namespace

std::vector<unsigned char> encodeHdrImage(const HdrImage& image, HdrFormat format) {
  try {
    return format == HdrFormat::Exr ? encodeExr(image) : encodePfm(image);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("encodeHdrImage: OpenEXR: {}", e.what()));
  }
}

void writeHdrImage(const HdrImage& image, const std::filesystem::path& path) {
  const std::optional<HdrFormat> format = hdrFormatFor(path);
  if (!format) {
    throw std::invalid_argument(fmt::format("writeHdrImage: '{}': the extension must be one of {}",
                                            path.string(), hdrExtensions()));
  }
  writeFileAtomically(path, encodeHdrImage(image, *format), "writeHdrImage");
}

HdrImage readHdrImage(const std::filesystem::path& path) {
  const std::optional<HdrFormat> format = hdrFormatFor(path);
  if (!format) badFile(path, fmt::format("the extension must be one of {}", hdrExtensions()));
  if (*format == HdrFormat::Exr) return readExr(path);
  const std::vector<unsigned char> bytes = detail::readFile("readHdrImage", path);
  return readPfm(path, std::string(bytes.begin(), bytes.end()));
}

HdrDifference compareHdr(const HdrImage& image, const HdrImage& reference, int block) {
  if (image.width() != reference.width() || image.height() != reference.height()) {
    throw std::invalid_argument(fmt::format("compareHdr: sizes differ: {}×{} and {}×{}",
                                            image.width(), image.height(), reference.width(),
                                            reference.height()));
  }
  if (block < 1) throw std::invalid_argument(fmt::format("compareHdr: block {} < 1", block));
  HdrDifference d;
  double se = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < image.pixels().size(); ++i) {
    const glm::dvec3 a(image.pixels()[i]), b(reference.pixels()[i]);
    const glm::dvec3 e = a - b;
    se += e.x * e.x + e.y * e.y + e.z * e.z;
    sum += b.x + b.y + b.z;
  }
  const double n = 3.0 * double(image.pixels().size());
  d.rmse = std::sqrt(se / n);
  d.referenceMean = sum / n;
  for (int by = 0; by < image.height(); by += block) {
    for (int bx = 0; bx < image.width(); bx += block) {
      glm::dvec3 diff(0.0);
      int count = 0;
      for (int y = by; y < std::min(by + block, image.height()); ++y) {
        for (int x = bx; x < std::min(bx + block, image.width()); ++x) {
          diff += glm::dvec3(image.at(x, y)) - glm::dvec3(reference.at(x, y));
          ++count;
        }
      }
      diff /= double(count);
      const double e = std::max({std::abs(diff.x), std::abs(diff.y), std::abs(diff.z)});
      if (e > d.largestBlockError) {
        d.largestBlockError = e;
        d.blockX = bx;
        d.blockY = by;
      }
    }
  }
  return d;
}

}  // namespace lightlab
