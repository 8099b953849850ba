// PNG encode/decode with libpng's classic API and in-memory I/O. The classic API (rather than
// the simplified png_image one) because the simplified API treats 16-bit data as linear light
// and converts gamma on read; the band-curve LUT must come back bit-exact.
#include "image/png_fast.h"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <fstream>
#include <iterator>

#include "image/image.h"

namespace toonc {
namespace {

struct ReadCursor {
  const std::vector<uint8_t>* bytes;
  size_t pos = 0;
};

void read_from_memory(png_structp png, png_bytep out, png_size_t count) {
  auto* cursor = static_cast<ReadCursor*>(png_get_io_ptr(png));
  if (cursor->pos + count > cursor->bytes->size()) png_error(png, "truncated png data");
  std::memcpy(out, cursor->bytes->data() + cursor->pos, count);
  cursor->pos += count;
}

void write_to_memory(png_structp png, png_bytep data, png_size_t count) {
  auto* out = static_cast<std::vector<uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + count);
}

void flush_memory(png_structp) {}

// libpng reports errors through longjmp; keep the message so the caller can say what failed.
void on_error(png_structp png, png_const_charp message) {
  auto* slot = static_cast<std::string*>(png_get_error_ptr(png));
  if (slot) *slot = message;
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

// Writes the rows row(0) .. row(height - 1), top first, already in PNG byte order; each pointer
// need only stay valid until the next call (libpng copies a row before asking for the next).
// `fast`: zlib level 1 and the SUB filter on every row, no filter search (see encode_png_fast).
bool encode_rows(int width, int height, int color_type, int bit_depth, const PngRowSource& row,
                 std::vector<uint8_t>* bytes, std::string* error, bool fast = false) {
  if (width <= 0 || height <= 0) {
    if (error) *error = "cannot write an empty image";
    return false;
  }
  std::string message;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &message, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    if (error) *error = "libpng could not allocate a writer";
    return false;
  }
  bytes->clear();
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    if (error) *error = "png encode failed: " + message;
    return false;
  }
  png_set_write_fn(png, bytes, write_to_memory, flush_memory);
  png_set_IHDR(png, info, width, height, bit_depth, color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (fast) {
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  }
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, row(y));  // what png_write_image does
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Decodes to either 8-bit RGBA or 16-bit gray, applying the libpng transforms that get there.
bool decode(const std::vector<uint8_t>& bytes, bool want_gray16, int* width, int* height,
            std::vector<uint8_t>* data, std::string* error) {
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) {
    if (error) *error = "not a png file";
    return false;
  }
  std::string message;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &message, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    if (error) *error = "libpng could not allocate a reader";
    return false;
  }
  ReadCursor cursor{&bytes, 0};
  std::vector<png_bytep> row_pointers;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    if (error) *error = "png decode failed: " + message;
    return false;
  }
  png_set_read_fn(png, &cursor, read_from_memory);
  png_set_user_limits(png, kMaxPngSide, kMaxPngSide);  // libpng refuses the IHDR, before any row
  png_set_chunk_malloc_max(png, kMaxPngChunkBytes);
  png_read_info(png, info);
  int color_type = png_get_color_type(png, info);
  int bit_depth = png_get_bit_depth(png, info);
  if (want_gray16) {
    if (color_type != PNG_COLOR_TYPE_GRAY) png_error(png, "expected a gray png");
    if (bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    png_set_swap(png);  // PNG stores 16-bit big-endian; hand back host order (little-endian)
  } else {
    if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(png);
    if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
    if (bit_depth == 16) png_set_strip_16(png);
    if (color_type == PNG_COLOR_TYPE_GRAY || color_type == PNG_COLOR_TYPE_GRAY_ALPHA)
      png_set_gray_to_rgb(png);
    if (!(color_type & PNG_COLOR_MASK_ALPHA)) png_set_filler(png, 0xff, PNG_FILLER_AFTER);
  }
  png_read_update_info(png, info);
  *width = static_cast<int>(png_get_image_width(png, info));
  *height = static_cast<int>(png_get_image_height(png, info));
  size_t rowbytes = png_get_rowbytes(png, info);
  data->assign(rowbytes * *height, 0);
  row_pointers.resize(*height);
  for (int y = 0; y < *height; ++y) row_pointers[y] = data->data() + rowbytes * y;
  png_read_image(png, row_pointers.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

bool write_file(const std::string& path, const std::vector<uint8_t>& bytes, std::string* error) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    if (error) *error = "cannot write " + path;
    return false;
  }
  return true;
}

bool read_file(const std::string& path, std::vector<uint8_t>* bytes, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (error) *error = "cannot read " + path;
    return false;
  }
  bytes->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

// An image's own rows, not copies: libpng only reads them.
PngRowSource image_rows(const ImageRGBA8& image) {
  return [&image](int y) { return image.at(0, y); };
}

}  // namespace

bool encode_png(const ImageRGBA8& image, std::vector<uint8_t>* bytes, std::string* error) {
  return encode_rows(image.width, image.height, PNG_COLOR_TYPE_RGB_ALPHA, 8, image_rows(image), bytes, error);
}

bool encode_png_fast(const ImageRGBA8& image, std::vector<uint8_t>* bytes, std::string* error) {
  return encode_png_fast(image.width, image.height, image_rows(image), bytes, error);
}

bool encode_png_fast(int width, int height, const PngRowSource& row, std::vector<uint8_t>* bytes, std::string* error) {
  return encode_rows(width, height, PNG_COLOR_TYPE_RGB_ALPHA, 8, row, bytes, error, true);
}

bool encode_png(const ImageGray16& image, std::vector<uint8_t>* bytes, std::string* error) {
  std::vector<std::vector<uint8_t>> rows(image.height);
  for (int y = 0; y < image.height; ++y) {
    rows[y].resize(static_cast<size_t>(image.width) * 2);
    for (int x = 0; x < image.width; ++x) {
      uint16_t v = image.pixels[static_cast<size_t>(y) * image.width + x];
      rows[y][2 * x] = static_cast<uint8_t>(v >> 8);  // PNG is big-endian
      rows[y][2 * x + 1] = static_cast<uint8_t>(v & 0xff);
    }
  }
  return encode_rows(image.width, image.height, PNG_COLOR_TYPE_GRAY, 16, [&rows](int y) { return rows[y].data(); },
                     bytes, error);
}

bool png_dimensions(const std::vector<uint8_t>& bytes, int* width, int* height, std::string* error) {
  // Signature (8 bytes), then the IHDR chunk: length (4), "IHDR" (4), width (4), height (4).
  if (bytes.size() < 24 || png_sig_cmp(bytes.data(), 0, 8) != 0 || std::memcmp(bytes.data() + 12, "IHDR", 4) != 0) {
    if (error) *error = "not a png file";
    return false;
  }
  auto be32 = [&](size_t at) {
    return (uint32_t(bytes[at]) << 24) | (uint32_t(bytes[at + 1]) << 16) | (uint32_t(bytes[at + 2]) << 8) | bytes[at + 3];
  };
  uint32_t w = be32(16), h = be32(20);
  if (w == 0 || h == 0 || w > 0x7FFFFFFF || h > 0x7FFFFFFF) {
    if (error) *error = "the png header gives an invalid size";
    return false;
  }
  *width = static_cast<int>(w);
  *height = static_cast<int>(h);
  return true;
}

bool decode_png(const std::vector<uint8_t>& bytes, ImageRGBA8* image, std::string* error) {
  std::vector<uint8_t> data;
  int w = 0, h = 0;
  if (!decode(bytes, false, &w, &h, &data, error)) return false;
  image->width = w;
  image->height = h;
  image->pixels = std::move(data);
  return true;
}

bool decode_png(const std::vector<uint8_t>& bytes, ImageGray16* image, std::string* error) {
  std::vector<uint8_t> data;
  int w = 0, h = 0;
  if (!decode(bytes, true, &w, &h, &data, error)) return false;
  image->width = w;
  image->height = h;
  image->pixels.resize(static_cast<size_t>(w) * h);
  if (data.size() == image->pixels.size() * 2) {
    std::memcpy(image->pixels.data(), data.data(), data.size());
  } else {  // an 8-bit gray file: widen so that 255 -> 65535
    for (size_t i = 0; i < image->pixels.size(); ++i) image->pixels[i] = static_cast<uint16_t>(data[i] * 257);
  }
  return true;
}

bool write_png(const std::string& path, const ImageRGBA8& image, std::string* error) {
  std::vector<uint8_t> bytes;
  return encode_png(image, &bytes, error) && write_file(path, bytes, error);
}

bool write_png(const std::string& path, const ImageGray16& image, std::string* error) {
  std::vector<uint8_t> bytes;
  return encode_png(image, &bytes, error) && write_file(path, bytes, error);
}

bool read_png(const std::string& path, ImageRGBA8* image, std::string* error) {
  std::vector<uint8_t> bytes;
  return read_file(path, &bytes, error) && decode_png(bytes, image, error);
}

bool read_png(const std::string& path, ImageGray16* image, std::string* error) {
  std::vector<uint8_t> bytes;
  return read_file(path, &bytes, error) && decode_png(bytes, image, error);
}

}  // namespace toonc
