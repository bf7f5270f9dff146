#include "platform/grey_png.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include <png.h>

namespace sky {

namespace {

// libpng reports an error by a longjmp back to the setjmp of the call that is running, so each
// call below sets one first and holds nothing with a destructor between the two.
class GreyPng16File final : public ImageRowWriter {
 public:
  GreyPng16File(const std::string& path, std::FILE* file, int width)
      : path_(path), file_(file), bytes_(static_cast<std::size_t>(width) * 2) {
    struct stat st {};
    regular_ = ::fstat(::fileno(file_), &st) == 0 && S_ISREG(st.st_mode);
  }

  ~GreyPng16File() override {
    if (png_) png_destroy_write_struct(&png_, &info_);
    if (file_) {  // never finished: no half image is left behind (a device such as /dev/full stays)
      std::fclose(file_);
      if (regular_) ::unlink(path_.c_str());
    }
  }

  bool start(int width, int height, std::string& error) {
    png_ = png_create_write_struct(PNG_LIBPNG_VER_STRING, this, onError, onWarning);
    info_ = png_ ? png_create_info_struct(png_) : nullptr;
    if (!info_) return error = "cannot write '" + path_ + "': out of memory for libpng", false;
    if (setjmp(png_jmpbuf(png_))) return failed(error);
    png_set_write_fn(png_, this, onWrite, onFlush);
    png_set_IHDR(png_, info_, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 16, PNG_COLOR_TYPE_GRAY,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png_, info_);
    return true;
  }

  bool writeRow(const std::vector<std::uint16_t>& samples, std::string& error) override {
    for (std::size_t i = 0; i < samples.size() && 2 * i + 1 < bytes_.size(); ++i) {  // big-endian, as PNG stores them
      bytes_[2 * i] = static_cast<png_byte>(samples[i] >> 8);
      bytes_[2 * i + 1] = static_cast<png_byte>(samples[i] & 0xff);
    }
    if (setjmp(png_jmpbuf(png_))) return failed(error);
    png_write_row(png_, bytes_.data());
    return true;
  }

  bool finish(std::string& error) override {
    if (setjmp(png_jmpbuf(png_))) return failed(error);
    png_write_end(png_, nullptr);
    // A full disk may show only when the last buffer goes out.
    const bool flushed = std::fflush(file_) == 0;
    if (!flushed) errno_ = errno;
    const bool closed = std::fclose(file_) == 0;
    if (flushed && !closed) errno_ = errno;
    file_ = nullptr;
    if (flushed && closed) return true;
    error = "cannot write '" + path_ + "' (close): " + std::strerror(errno_);
    if (regular_) ::unlink(path_.c_str());
    return false;
  }

 private:
  static GreyPng16File* self(png_structp png) { return static_cast<GreyPng16File*>(png_get_io_ptr(png)); }

  static void onWrite(png_structp png, png_bytep data, png_size_t length) {
    GreyPng16File* f = self(png);
    if (std::fwrite(data, 1, length, f->file_) != length) {
      f->errno_ = errno;
      png_error(png, "write");
    }
  }
  static void onFlush(png_structp png) {
    GreyPng16File* f = self(png);
    if (std::fflush(f->file_) != 0) {
      f->errno_ = errno;
      png_error(png, "write");
    }
  }
  static void onError(png_structp png, png_const_charp message) {
    auto* f = static_cast<GreyPng16File*>(png_get_error_ptr(png));
    std::snprintf(f->message_, sizeof f->message_, "%s", message);
    png_longjmp(png, 1);  // returning would have libpng print the message itself
  }
  static void onWarning(png_structp, png_const_charp) {}

  bool failed(std::string& error) const {
    error = "cannot write '" + path_ + "' (" + message_ + "): " +
            (errno_ != 0 ? std::strerror(errno_) : "libpng could not encode it");
    return false;
  }

  std::string path_;
  std::FILE* file_;
  bool regular_ = false;  // a file of its own, removed when the image fails
  std::vector<png_byte> bytes_;  // one row as PNG stores it
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  int errno_ = 0;           // why the last write failed
  char message_[128] = "";  // libpng's last error
};

}  // namespace

std::unique_ptr<ImageRowWriter> createGreyPng16File(const std::string& path, int width, int height, std::string& error) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) {
    error = "cannot write '" + path + "' (open): " + std::strerror(errno);
    return nullptr;
  }
  auto png = std::make_unique<GreyPng16File>(path, file, width);
  if (!png->start(width, height, error)) return nullptr;
  return png;
}

}  // namespace sky
