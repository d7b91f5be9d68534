// A stream buffer that counts the lines a reader has consumed, so that SAX
// callbacks (the JSON readers of `qwell check` and `qwell check-trajectory`)
// know which line of the input they are on; it reads 64 KiB of the source at
// a time.
#pragma once

#include <algorithm>
#include <streambuf>

namespace qwell {

class LineCountingBuffer : public std::streambuf {
 public:
  LineCountingBuffer(std::streambuf* source, long first_line) : source_(source), lines_before_(first_line - 1) {}
  // The line of the next character to be read.
  long line() const { return lines_before_ + static_cast<long>(std::count(eback(), gptr(), '\n')) + 1; }

 protected:
  int_type underflow() override {
    lines_before_ += static_cast<long>(std::count(eback(), gptr(), '\n'));
    const std::streamsize n = source_->sgetn(buffer_, sizeof buffer_);
    if (n <= 0) return traits_type::eof();
    setg(buffer_, buffer_, buffer_ + n);
    return traits_type::to_int_type(buffer_[0]);
  }

 private:
  std::streambuf* source_;
  char buffer_[1 << 16];
  long lines_before_;
};

}  // namespace qwell
