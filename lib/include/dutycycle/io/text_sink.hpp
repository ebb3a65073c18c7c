#pragma once
// Where a use case writes its text: standard output, a file written atomically, a test's buffer.
#include <string_view>

namespace dutycycle {

class TextSink {
 public:
  virtual ~TextSink() = default;
  virtual void write(std::string_view text) = 0;
  /// Makes what was written so far visible to the reader (a streaming filter answers each input
  /// line at once); a file written atomically shows nothing before it is committed.
  virtual void flush() = 0;
};

}  // namespace dutycycle
